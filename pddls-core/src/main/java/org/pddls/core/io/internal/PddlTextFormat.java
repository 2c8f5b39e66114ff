package org.pddls.core.io.internal;

import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.io.DocumentFormat;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;

/**
 * The PDDL text formats: both read with the one parser (plain PDDL is PDDLS without a context) and differ
 * only in what the canonical writer keeps. Reading runs the parser only; checking is the caller's choice.
 */
abstract class PddlTextFormat implements DocumentFormat {

  private final String name;
  private final List<String> extensions;
  private final PddlWriter writer;

  PddlTextFormat(String name, List<String> extensions, WriterSettings writerSettings) {
    this.name = name;
    this.extensions = List.copyOf(extensions);
    this.writer = PddlWriter.create(writerSettings);
  }

  @Override
  public String name() {
    return name;
  }

  @Override
  public List<String> fileExtensions() {
    return extensions;
  }

  @Override
  public PddlDocument read(Path file, ErrorHandler handler) {
    return PddlParser.create().parse(file, handler);
  }

  @Override
  public void write(PddlDocument document, OutputStream out) {
    // Rendered to a string first so that a writer failure leaves nothing on the stream.
    String text = writer.write(document);
    try {
      Writer w = new OutputStreamWriter(out, StandardCharsets.UTF_8);
      w.write(text);
      w.flush();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  @Override
  public String toString() {
    return name;
  }
}
