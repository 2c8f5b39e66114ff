package org.pddls.jena.json.internal;

import java.io.OutputStream;
import java.nio.file.Path;
import java.util.List;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.model.PddlDocument;
import org.pddls.jena.json.PddlJson;

/** {@code json}: PDDL-JSON, registered through {@code META-INF/services}. */
public final class JsonDocumentFormat implements DocumentFormat {
  private final PddlJson json = PddlJson.create();

  @Override
  public String name() {
    return "json";
  }

  @Override
  public List<String> fileExtensions() {
    return List.of(".json");
  }

  @Override
  public PddlDocument read(Path file, ErrorHandler handler) {
    return json.read(file, handler);
  }

  @Override
  public void write(PddlDocument document, OutputStream out) {
    json.write(document, out);
  }
}
