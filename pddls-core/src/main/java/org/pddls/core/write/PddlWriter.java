package org.pddls.core.write;

import org.pddls.core.model.PddlDocument;
import org.pddls.core.write.internal.DocumentWriter;

/**
 * The canonical writer: deterministic, readable PDDL (sections in a fixed order, one structure per block),
 * such that parsing what it writes gives back an equal model. Writing is linear in the size of the model;
 * {@link #write(PddlDocument, Appendable)} streams, so give it a buffered writer for large problems.
 * Thread-safe: a writer holds only its settings.
 */
public final class PddlWriter {

  private final WriterSettings settings;

  private PddlWriter(WriterSettings settings) {
    this.settings = settings;
  }

  public static PddlWriter create(WriterSettings settings) {
    return new PddlWriter(settings);
  }

  public WriterSettings settings() {
    return settings;
  }

  public String write(PddlDocument document) {
    StringBuilder sb = new StringBuilder();
    write(document, sb);
    return sb.toString();
  }

  /**
   * Writes {@code document}, ending with a newline.
   *
   * @throws java.io.UncheckedIOException when {@code out} fails
   */
  public void write(PddlDocument document, Appendable out) {
    DocumentWriter.write(document, settings.includeContext(), settings.indent(), out);
  }
}
