package org.pddls.jena.context.internal;

/** Lexical facts about IRIs that JSON-LD 1.1 relies on (RFC 3986 scheme, gen-delims, compact IRI shape). */
public final class Iris {

  private Iris() {}

  /** JSON-LD 1.1 uses a simple term as a prefix automatically only if its IRI ends in one of these. */
  private static final String GEN_DELIMS = ":/?#[]@";

  /** {@code scheme ":"} with scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ). */
  public static boolean hasScheme(String text) {
    int colon = text.indexOf(':');
    if (colon <= 0) {
      return false;
    }
    if (!isAsciiLetter(text.charAt(0))) {
      return false;
    }
    for (int i = 1; i < colon; i++) {
      char ch = text.charAt(i);
      if (!(isAsciiLetter(ch) || (ch >= '0' && ch <= '9') || ch == '+' || ch == '-' || ch == '.')) {
        return false;
      }
    }
    return true;
  }

  public static boolean endsWithGenDelim(String iri) {
    return !iri.isEmpty() && GEN_DELIMS.indexOf(iri.charAt(iri.length() - 1)) >= 0;
  }

  /**
   * The prefix of a value shaped like a compact IRI ({@code prefix:suffix}, suffix not starting with
   * {@code //}, prefix not {@code _}), or {@code null}. Whether it is one is for the JSON-LD processor.
   */
  public static String compactPrefix(String text) {
    int colon = text.indexOf(':');
    if (colon <= 0 || text.startsWith("//", colon + 1)) {
      return null;
    }
    String prefix = text.substring(0, colon);
    if (prefix.equals("_") || prefix.startsWith("@")) {
      return null;
    }
    return prefix;
  }

  /** A term JSON-LD 1.1 may flag with {@code @prefix}: no colon, no slash, not a keyword. */
  public static boolean isSimpleTerm(String term) {
    return !term.isEmpty() && !term.startsWith("@") && term.indexOf(':') < 0 && term.indexOf('/') < 0;
  }

  private static boolean isAsciiLetter(char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z');
  }
}
