package org.pddls.jena.json.internal;

import java.util.regex.Pattern;

/**
 * What a string read from PDDL-JSON, PDDL-JSON-LD or RDF may be, by the place it takes in PDDL text. The
 * PDDL writer prints names, operators and IRIs as they are, so a string that is not one token of the
 * PDDLS lexer (a {@code )} or a line end in an object name) would change the structure of the written
 * document; such strings are refused where they are read.
 *
 * <p>The patterns are the lexer's ({@code PddlsLexer.g4}): a name is a letter or {@code _} (or a digit)
 * followed by letters, digits, {@code _ . -}, and not a number.
 */
public final class Tokens {
  private Tokens() {}

  /** The kinds of strings, each with what the diagnostic says it must be. */
  public enum Kind {
    NAME("a PDDL name (a letter or '_' followed by letters, digits, '-', '_' or '.')"),
    VARIABLE("a PDDL variable ('?' followed by letters, digits, '-', '_' or '.')"),
    REQUIREMENT("a requirement (':' followed by a lower-case letter and letters, digits, '-' or '_')"),
    OPERATOR("an operator (a word or one of < <= = >= > + - * /)"),
    TERM("a context term (a PDDL name, a JSON-LD keyword such as @vocab, or a compact IRI)"),
    IRI("an IRI (no line ends, control characters, '\"' or '\\')");

    private final String description;

    Kind(String description) {
      this.description = description;
    }

    public String description() {
      return description;
    }
  }

  private static final String NAME_CHARS = "[\\p{L}\\p{N}_.\\-]*";
  private static final Pattern NAME = Pattern.compile("(?:[\\p{L}_]|[0-9])" + NAME_CHARS);
  private static final Pattern NUMBER = Pattern.compile("-?[0-9]+(?:\\.[0-9]*)?|-?\\.[0-9]+");
  private static final Pattern VARIABLE = Pattern.compile("\\?[\\p{L}0-9_]" + NAME_CHARS);
  private static final Pattern REQUIREMENT = Pattern.compile(":[a-z]" + NAME_CHARS);
  private static final Pattern OPERATOR = Pattern.compile("[\\p{L}\\p{N}_.\\-]+|<=?|>=?|=|\\+|\\*|/");
  private static final Pattern KEYWORD = Pattern.compile("@[a-z][a-z0-9_-]*");
  private static final Pattern COMPACT_IRI = Pattern.compile("\\p{L}[\\p{L}\\p{N}_.+\\-]*:[^\\s();\"<>]*");

  public static boolean isValid(Kind kind, String s) {
    return switch (kind) {
      case NAME -> isName(s);
      case VARIABLE -> VARIABLE.matcher(s).matches();
      case REQUIREMENT -> REQUIREMENT.matcher(s).matches();
      case OPERATOR -> OPERATOR.matcher(s).matches();
      case TERM -> isName(s) || KEYWORD.matcher(s).matches() || COMPACT_IRI.matcher(s).matches();
      case IRI -> isIriText(s);
    };
  }

  public static boolean isName(String s) {
    return NAME.matcher(s).matches() && !NUMBER.matcher(s).matches();
  }

  private static boolean isIriText(String s) {
    if (s.isEmpty()) {
      return false;
    }
    for (int i = 0; i < s.length(); i++) {
      char c = s.charAt(i);
      if (c < 0x20 || c == 0x7f || c == '"' || c == '\\' || Character.isISOControl(c)
          || c == '\u2028' || c == '\u2029') {
        return false;
      }
    }
    return true;
  }

  /** The string as a diagnostic quotes it: control characters escaped, long strings cut. */
  public static String quote(String s) {
    StringBuilder sb = new StringBuilder("\"");
    int limit = 60;
    for (int i = 0; i < s.length(); i++) {
      if (i == limit) {
        sb.append("...(").append(s.length()).append(" characters)");
        break;
      }
      char c = s.charAt(i);
      switch (c) {
        case '\n' -> sb.append("\\n");
        case '\r' -> sb.append("\\r");
        case '\t' -> sb.append("\\t");
        case '"' -> sb.append("\\\"");
        case '\\' -> sb.append("\\\\");
        default -> {
          if (Character.isISOControl(c)) {
            sb.append(String.format(java.util.Locale.ROOT, "\\u%04x", (int) c));
          } else {
            sb.append(c);
          }
        }
      }
    }
    return sb.append('"').toString();
  }
}
