package org.pddls.reasoning.kb.internal;

import java.nio.charset.StandardCharsets;

/**
 * Positions from parsers that end lines at LF only (RIOT, the OWL API's JavaCC parsers), given as the
 * PDDLS parser gives them, where a lone CR, a CRLF and an LF each end one line: in a file written with
 * lone CRs, every such parser's error would otherwise be on line 1.
 */
final class LineEndPositions {

  private LineEndPositions() {}

  /** {line, column}: unchanged when the text has no lone CR or the position is not in it. */
  static int[] remap(byte[] content, int line, int column) {
    if (line < 1 || content == null || !hasLoneCr(content)) {
      return new int[] {line, column};
    }
    String text = new String(content, StandardCharsets.UTF_8);
    int offset = lineStart(text, line);
    if (offset < 0) {
      return new int[] {line, column};
    }
    offset = Math.min(text.length(), offset + Math.max(column, 1) - 1);
    int realLine = 1;
    int lineStart = 0;
    for (int i = 0; i < offset; i++) {
      char c = text.charAt(i);
      if (c == '\n' || c == '\r' && (i + 1 >= text.length() || text.charAt(i + 1) != '\n')) {
        realLine++;
        lineStart = i + 1;
      }
    }
    return new int[] {realLine, offset - lineStart + 1};
  }

  /** The offset where line {@code line} (from 1, lines ending at LF) starts in {@code text}, or -1 beyond it. */
  static int lineStart(String text, int line) {
    int offset = 0;
    for (int l = 1; l < line; l++) {
      int lf = text.indexOf('\n', offset);
      if (lf < 0) {
        return -1;
      }
      offset = lf + 1;
    }
    return offset;
  }

  private static boolean hasLoneCr(byte[] b) {
    for (int i = 0; i < b.length; i++) {
      if (b[i] == '\r' && (i + 1 == b.length || b[i + 1] != '\n')) {
        return true;
      }
    }
    return false;
  }
}
