package org.pddls.jena.rdf.internal;

import java.io.OutputStream;
import java.nio.file.Path;
import java.util.List;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.rdf.PddlRdf;

/**
 * {@code jsonld}: PDDL-JSON-LD. Written with its {@code @context} and symbol tables; read with the strict
 * PDDL-JSON decoder (which accepts those additions), so errors point at lines and columns.
 */
public final class JsonLdDocumentFormat implements DocumentFormat {
  private final PddlRdf rdf = PddlRdf.create();
  private final PddlJson json = PddlJson.create();

  @Override
  public String name() {
    return "jsonld";
  }

  @Override
  public List<String> fileExtensions() {
    return List.of(".jsonld");
  }

  @Override
  public PddlDocument read(Path file, ErrorHandler handler) {
    return json.read(file, handler);
  }

  @Override
  public void write(PddlDocument document, OutputStream out) {
    PddlJson.writeText(rdf.toJsonLdText(document), out);
  }
}
