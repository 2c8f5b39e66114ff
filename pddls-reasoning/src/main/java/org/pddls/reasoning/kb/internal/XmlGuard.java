package org.pddls.reasoning.kb.internal;

import java.util.Optional;
import java.util.regex.Pattern;

/**
 * Refuses XML documents whose DOCTYPE could make a parser read something else or blow up, before any parser
 * sees them: an external DTD ({@code <!DOCTYPE x SYSTEM ...>}), external or parameter entities, and more
 * internal entities than a hand-written ontology has. Internal general entities ({@code <!ENTITY owl
 * "http://www.w3.org/2002/07/owl#">}, as Protégé writes) pass. The parsers are configured safely as well
 * (JDK secure processing, OWL API entity limit); this check does not depend on which parser the classpath
 * brings. The check reads the text decoded as the parser decodes it ({@link XmlText}), so that re-encoding
 * a document (UTF-16, EBCDIC, ...) cannot hide its DOCTYPE, and it reads the prolog and the internal subset
 * as XML does (comments, processing instructions, quoted values), so that a {@code ]>} inside a comment
 * or a value cannot end the subset early; a prolog that does not end within the first {@value #HEAD_BYTES}
 * bytes is refused rather than read further.
 */
public final class XmlGuard {

  private static final int HEAD_BYTES = 1 << 20;
  private static final int MAX_ENTITIES = 256;
  private static final int MAX_REFERENCES_PER_ENTITY = 16;
  private static final Pattern REFERENCE = Pattern.compile("&[^;\\s]+;");

  private XmlGuard() {}

  /** Why the document is refused, or empty when it may be parsed. */
  public static Optional<String> check(byte[] content) {
    String head = XmlText.head(content, HEAD_BYTES);
    boolean whole = content.length <= HEAD_BYTES;
    Scan scan = new Scan(head);
    try {
      return scan.prolog();
    } catch (EndOfHead e) {
      return whole && !scan.inDoctype
          ? Optional.empty()
          : Optional.of(whole
              ? "the DOCTYPE does not end; refused"
              : "the XML prolog (before the root element) is longer than " + (HEAD_BYTES >> 20) + " MiB; refused");
    }
  }

  /** The text ended before the prolog or the DOCTYPE did. */
  private static final class EndOfHead extends RuntimeException {
    EndOfHead() {
      super(null, null, false, false);
    }
  }

  private static final class Scan {
    private final String text;
    private int at;
    boolean inDoctype;

    Scan(String text) {
      this.text = text;
    }

    Optional<String> prolog() {
      if (text.startsWith("\uFEFF")) {
        at = 1;
      }
      while (true) {
        skipSpace();
        if (looking("<?")) {
          skipPast("?>");
        } else if (looking("<!--")) {
          skipPast("-->");
        } else if (looking("<!DOCTYPE")) {
          inDoctype = true;
          return doctype();
        } else {
          return Optional.empty();
        }
      }
    }

    private Optional<String> doctype() {
      at += "<!DOCTYPE".length();
      skipSpace();
      name();
      skipSpace();
      if (looking("SYSTEM") || looking("PUBLIC")) {
        return Optional.of("the DOCTYPE names an external DTD, which is never read");
      }
      if (!looking("[")) {
        return Optional.empty();
      }
      at++;
      int entities = 0;
      while (true) {
        skipSpace();
        if (looking("]")) {
          return Optional.empty();
        } else if (looking("<!--")) {
          skipPast("-->");
        } else if (looking("<?")) {
          skipPast("?>");
        } else if (looking("%")) {
          return Optional.of("parameter entity reference " + name() + " in the DOCTYPE; parameter entities are refused");
        } else if (looking("<!ENTITY")) {
          at += "<!ENTITY".length();
          skipSpace();
          if (looking("%")) {
            at++;
            skipSpace();
            return Optional.of("parameter entity %" + name() + " declared; parameter entities are refused");
          }
          String name = name();
          skipSpace();
          if (looking("SYSTEM") || looking("PUBLIC")) {
            return Optional.of("external entity &" + name + "; declared (" + text.substring(at, at + 6)
                + "); external entities are never read");
          }
          String value = quoted();
          if (REFERENCE.matcher(value).results().count() > MAX_REFERENCES_PER_ENTITY) {
            return Optional.of("entity &" + name + "; expands into many other entities; refused");
          }
          if (++entities > MAX_ENTITIES) {
            return Optional.of("more than " + MAX_ENTITIES + " entities declared; refused");
          }
          endOfDeclaration();
        } else if (looking("<!")) {
          endOfDeclaration();
        } else {
          return Optional.of("unexpected text in the DOCTYPE's internal subset; refused");
        }
      }
    }

    /** Up to and past the {@code >} that ends a declaration, skipping quoted values. */
    private void endOfDeclaration() {
      while (true) {
        char c = charAt(at);
        if (c == '"' || c == '\'') {
          quoted();
        } else {
          at++;
          if (c == '>') {
            return;
          }
        }
      }
    }

    private String quoted() {
      char quote = charAt(at);
      if (quote != '"' && quote != '\'') {
        return "";
      }
      int end = text.indexOf(quote, at + 1);
      if (end < 0) {
        throw new EndOfHead();
      }
      String value = text.substring(at + 1, end);
      at = end + 1;
      return value;
    }

    private String name() {
      int start = at;
      while (at < text.length() && !Character.isWhitespace(text.charAt(at)) && "[]>\"'".indexOf(text.charAt(at)) < 0) {
        at++;
      }
      if (at >= text.length()) {
        throw new EndOfHead();
      }
      return text.substring(start, at);
    }

    private void skipPast(String end) {
      int found = text.indexOf(end, at);
      if (found < 0) {
        throw new EndOfHead();
      }
      at = found + end.length();
    }

    private void skipSpace() {
      while (at < text.length() && Character.isWhitespace(text.charAt(at))) {
        at++;
      }
      if (at >= text.length()) {
        throw new EndOfHead();
      }
    }

    private boolean looking(String s) {
      if (text.length() - at < s.length() && s.startsWith(text.substring(at))) {
        throw new EndOfHead();
      }
      return text.startsWith(s, at);
    }

    private char charAt(int i) {
      if (i >= text.length()) {
        throw new EndOfHead();
      }
      return text.charAt(i);
    }
  }
}
