package org.pddls.core.write;

import java.io.IOException;
import java.io.UncheckedIOException;
import org.pddls.core.model.PddlDocument;

/**
 * The canonical writer: deterministic, readable PDDL (sections in a fixed order, one structure per block),
 * such that parsing what it writes gives back an equal model.
 */
public final class PddlWriter {

  private final WriterSettings settings;

  private PddlWriter(WriterSettings settings) {
    this.settings = settings;
  }

  public static PddlWriter create(WriterSettings settings) {
    return new PddlWriter(settings);
  }

  public String write(PddlDocument document) {
    StringBuilder sb = new StringBuilder();
    write(document, sb);
    return sb.toString();
  }

  public void write(PddlDocument document, Appendable out) {
    throw new UnsupportedOperationException("in progress");
  }
}
