package org.pddls.bench;

import java.io.IOException;
import java.io.Writer;

/** Writes the pieces of a generated problem; no formatting choices left to the shapes. */
final class ProblemText {

  private static final int NAMES_PER_LINE = 16;

  private final Writer out;

  ProblemText(Writer out) {
    this.out = out;
  }

  void raw(String text) throws IOException {
    out.write(text);
  }

  /** {@code prefix0 prefix1 ... - type}, sixteen names a line, each line ending in its type. */
  void names(String prefix, int count, String type) throws IOException {
    for (int i = 0; i < count; i += NAMES_PER_LINE) {
      out.write("   ");
      for (int j = i; j < Math.min(count, i + NAMES_PER_LINE); j++) {
        out.write(' ');
        out.write(prefix);
        out.write(Integer.toString(j));
      }
      out.write(" - ");
      out.write(type);
      out.write('\n');
    }
  }

  /** One binary atom on its own line. */
  void atom(String predicate, String a, String b) throws IOException {
    out.write("    (");
    out.write(predicate);
    out.write(' ');
    out.write(a);
    out.write(' ');
    out.write(b);
    out.write(")\n");
  }
}
