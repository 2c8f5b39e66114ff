package org.pddls.jena.rdf.internal;

import java.io.OutputStream;
import java.nio.file.Path;
import java.util.List;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.riot.Lang;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.rdf.PddlRdf;

/** An RDF syntax as a document format: the document's graph (from its JSON-LD) written or read by Jena. */
abstract class RdfDocumentFormat implements DocumentFormat {
  private final String name;
  private final String extension;
  private final Lang lang;
  private final PddlRdf rdf = PddlRdf.create();

  RdfDocumentFormat(String name, String extension, Lang lang) {
    this.name = name;
    this.extension = extension;
    this.lang = lang;
  }

  @Override
  public String name() {
    return name;
  }

  @Override
  public List<String> fileExtensions() {
    return List.of(extension);
  }

  @Override
  public PddlDocument read(Path file, ErrorHandler handler) {
    Model model = rdf.readRdf(file, lang, handler);
    return rdf.fromRdf(model, file.toString(), handler);
  }

  @Override
  public void write(PddlDocument document, OutputStream out) {
    rdf.writeRdf(rdf.toRdf(document), lang, out);
  }
}
