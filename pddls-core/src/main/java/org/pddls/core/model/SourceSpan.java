package org.pddls.core.model;

import java.util.Objects;

/**
 * Where a construct was written: file, first line and column, last line and column (all 1-based, columns
 * count characters). Two spans are equal when they are the same place. Positions are metadata, not meaning:
 * model constructs leave their spans out of their own equality, so that a model written by the canonical
 * writer and parsed again equals the model it came from.
 */
public record SourceSpan(String file, int line, int column, int endLine, int endColumn) {

  /** The span of constructs built in code rather than parsed. */
  public static final SourceSpan NONE = new SourceSpan("", 0, 0, 0, 0);

  public SourceSpan {
    file = Objects.requireNonNullElse(file, "");
  }

  public static SourceSpan at(String file, int line, int column) {
    return new SourceSpan(file, line, column, line, column);
  }

  public boolean isKnown() {
    return line > 0;
  }

  /** gcc style: {@code file:line:column}. */
  public String label() {
    String f = file.isEmpty() ? "<input>" : file;
    return isKnown() ? f + ":" + line + ":" + column : f;
  }

  @Override
  public String toString() {
    return label();
  }
}
