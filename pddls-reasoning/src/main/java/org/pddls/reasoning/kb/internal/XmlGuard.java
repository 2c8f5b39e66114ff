package org.pddls.reasoning.kb.internal;

import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Refuses XML documents whose DOCTYPE could make a parser read something else or blow up, before any parser
 * sees them: an external DTD ({@code <!DOCTYPE x SYSTEM ...>}), external or parameter entities, and more
 * internal entities than a hand-written ontology has. Internal general entities ({@code <!ENTITY owl
 * "http://www.w3.org/2002/07/owl#">}, as Protégé writes) pass. The parsers are configured safely as well
 * (JDK secure processing, OWL API entity limit); this check does not depend on which parser the classpath
 * brings. The check reads the text decoded as the parser decodes it ({@link XmlText}), so that re-encoding
 * a document (UTF-16, EBCDIC, ...) cannot hide its DOCTYPE.
 */
public final class XmlGuard {

  private static final int MAX_ENTITIES = 256;
  private static final int MAX_REFERENCES_PER_ENTITY = 16;
  private static final Pattern DOCTYPE_START = Pattern.compile("<!DOCTYPE\\s+[^\\s\\[>]+");
  private static final Pattern EXTERNAL_ID = Pattern.compile("\\G\\s+(SYSTEM|PUBLIC)\\b");
  private static final Pattern ENTITY =
      Pattern.compile("<!ENTITY\\s+(%\\s+)?([^\\s]+)\\s+(SYSTEM|PUBLIC|\"[^\"]*\"|'[^']*')");
  private static final Pattern REFERENCE = Pattern.compile("&[^;\\s]+;");

  private XmlGuard() {}

  /** Why the document is refused, or empty when it may be parsed. */
  public static Optional<String> check(byte[] content) {
    String head = XmlText.head(content, 1 << 20);
    Matcher doctype = DOCTYPE_START.matcher(head);
    if (!doctype.find()) {
      return Optional.empty();
    }
    if (EXTERNAL_ID.matcher(head).region(doctype.end(), head.length()).lookingAt()) {
      return Optional.of("the DOCTYPE names an external DTD, which is never read");
    }
    int end = head.indexOf("]>", doctype.end());
    String subset = head.substring(doctype.end(), end < 0 ? head.length() : end);
    Matcher entity = ENTITY.matcher(subset);
    int count = 0;
    while (entity.find()) {
      if (entity.group(1) != null) {
        return Optional.of("parameter entity %" + entity.group(2) + " declared; parameter entities are refused");
      }
      String value = entity.group(3);
      if (value.equals("SYSTEM") || value.equals("PUBLIC")) {
        return Optional.of("external entity &" + entity.group(2) + "; declared (" + value
            + "); external entities are never read");
      }
      if (REFERENCE.matcher(value).results().count() > MAX_REFERENCES_PER_ENTITY) {
        return Optional.of("entity &" + entity.group(2) + "; expands into many other entities; refused");
      }
      if (++count > MAX_ENTITIES) {
        return Optional.of("more than " + MAX_ENTITIES + " entities declared; refused");
      }
    }
    return Optional.empty();
  }
}
