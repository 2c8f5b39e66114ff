package org.pddls.core.model;

import java.util.Locale;

/**
 * What a PDDL name is, once for every module: the parser's {@code NAME} token (letters of any script, digits,
 * {@code _}, {@code -} and {@code .}, not starting with {@code -} or {@code .}, and not a number), and how
 * names compare: case-insensitively, by {@link #key(String)}.
 */
public final class PddlNames {

  private PddlNames() {}

  /**
   * Whether {@code text} is one PDDL name as the parser reads it. Word keywords ({@code and}, {@code at}) are
   * names too, as the parser accepts them wherever a name may stand.
   */
  public static boolean isValid(String text) {
    if (text == null || text.isEmpty()) {
      return false;
    }
    int first = text.codePointAt(0);
    if (!(Character.isLetter(first) || first == '_' || isAsciiDigit(first))) {
      return false;
    }
    boolean onlyNumber = isAsciiDigit(first);
    boolean seenDot = false;
    for (int i = Character.charCount(first); i < text.length(); ) {
      int c = text.codePointAt(i);
      if (!isNameChar(c)) {
        return false;
      }
      if (isAsciiDigit(c)) {
        // digits keep a number a number
      } else if (c == '.' && !seenDot) {
        seenDot = true;
      } else {
        onlyNumber = false;
      }
      i += Character.charCount(c);
    }
    return !onlyNumber;
  }

  /** The key names compare by: PDDL names are case-insensitive; the model keeps each name's spelling. */
  public static String key(String name) {
    for (int i = 0; i < name.length(); i++) {
      char c = name.charAt(i);
      if (c >= 'A' && c <= 'Z' || c > 0x7f) {
        return name.toLowerCase(Locale.ROOT);
      }
    }
    return name;
  }

  /** Whether two names are the same name. */
  public static boolean same(String a, String b) {
    return key(a).equals(key(b));
  }

  private static boolean isAsciiDigit(int c) {
    return c >= '0' && c <= '9';
  }

  // The lexer's NAME_CHAR: [\p{L}\p{N}_.\-].
  private static boolean isNameChar(int c) {
    if (Character.isLetter(c) || c == '_' || c == '.' || c == '-') {
      return true;
    }
    int type = Character.getType(c);
    return type == Character.DECIMAL_DIGIT_NUMBER || type == Character.LETTER_NUMBER
        || type == Character.OTHER_NUMBER;
  }
}
