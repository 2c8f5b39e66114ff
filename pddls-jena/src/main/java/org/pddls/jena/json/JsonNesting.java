package org.pddls.jena.json;

/**
 * How deeply a JSON text nests, found without parsing it: the JSON parsers that read context documents and
 * request bodies build and process nesting by recursion, so a document of some thousands of levels would
 * overflow the stack. Counts {@code {} and {@code [} outside strings, in UTF-8 (or any ASCII-compatible)
 * bytes.
 */
public final class JsonNesting {

  /** The deepest nesting read where nothing else is said: PDDL-JSON's default. */
  public static final int MAX_DEPTH = PddlJsonSettings.DEFAULT.maxNestingDepth();

  private JsonNesting() {}

  /** The line and column (from 1) of the first bracket deeper than {@code max}, or null. */
  public static int[] firstTooDeep(byte[] json, int max) {
    int depth = 0;
    int line = 1;
    int column = 0;
    boolean inString = false;
    for (int i = 0; i < json.length; i++) {
      byte b = json[i];
      column++;
      if (b == '\n') {
        line++;
        column = 0;
      } else if (inString) {
        if (b == '\\') {
          i++;
          column++;
        } else if (b == '"') {
          inString = false;
        }
      } else if (b == '"') {
        inString = true;
      } else if (b == '{' || b == '[') {
        if (++depth > max) {
          return new int[] {line, column};
        }
      } else if ((b == '}' || b == ']') && depth > 0) {
        depth--;
      }
    }
    return null;
  }
}
