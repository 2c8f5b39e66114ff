package org.pddls.core.parser.internal;

/**
 * Line ends as PDDL files come: LF, CRLF and a lone CR (old Mac files) each end a line. The lexer counts LF
 * only, so a lone CR is read as LF; the text keeps its length, and so every offset and column.
 */
final class LineEnds {

  private LineEnds() {}

  static String loneCrAsLf(String text) {
    int cr = text.indexOf('\r');
    if (cr < 0) {
      return text;
    }
    char[] chars = text.toCharArray();
    for (int i = cr; i < chars.length; i++) {
      if (chars[i] == '\r' && (i + 1 == chars.length || chars[i + 1] != '\n')) {
        chars[i] = '\n';
      }
    }
    return new String(chars);
  }

  /** Whether the byte at {@code i} ends a line: LF, or CR not followed by LF. */
  static boolean endsLine(byte[] bytes, int i) {
    return bytes[i] == '\n' || bytes[i] == '\r' && (i + 1 == bytes.length || bytes[i + 1] != '\n');
  }
}
