package org.pddls.reasoning.kb.internal;

import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The position in a JavaCC parse error's message ({@code "... at line 4, column 5."}): the OWL API's
 * functional syntax parser wraps such an error in an {@code OWLParserException} that says "Line 0", and its
 * generated token classes are not accessible, so the message is the only place the position is kept.
 */
final class JavaCcPositions {
  private static final Pattern AT = Pattern.compile("at line (\\d+), column (\\d+)");

  private JavaCcPositions() {}

  /** {line, column} or null. */
  static int[] of(Throwable t) {
    String m = t.getMessage();
    if (m == null) {
      return null;
    }
    Matcher at = AT.matcher(m);
    return at.find() ? new int[] {Integer.parseInt(at.group(1)), Integer.parseInt(at.group(2))} : null;
  }
}
