package org.pddls.reasoning.kb.internal;

import java.util.Optional;
import java.util.regex.Pattern;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * Tells a knowledge file's syntax from its first few kilobytes, for names without a telling extension
 * ({@code .owl}, none). Looks past comments and the XML prolog to the first construct.
 */
public final class FormatSniffer {

  private static final int WINDOW = 8192;
  private static final Pattern XML_COMMENT_OR_PI = Pattern.compile("(?s)<\\?.*?\\?>|<!--.*?-->");
  private static final Pattern DOCTYPE = Pattern.compile("(?s)<!DOCTYPE[^\\[>]*(\\[.*?\\])?\\s*>");
  private static final Pattern LINE_COMMENT = Pattern.compile("(?m)^\\s*#.*$");

  private FormatSniffer() {}

  public static Optional<KnowledgeFormat> sniff(byte[] content) {
    String head = XmlText.head(content, WINDOW);
    if (!head.isEmpty() && head.charAt(0) == '\uFEFF') {
      head = head.substring(1);
    }
    String trimmed = head.strip();
    if (trimmed.startsWith("<?xml") || trimmed.startsWith("<!") || looksLikeXmlElement(trimmed)) {
      String body = DOCTYPE.matcher(XML_COMMENT_OR_PI.matcher(trimmed).replaceAll("")).replaceAll("").strip();
      if (body.startsWith("<rdf:RDF") || body.matches("(?s)<[A-Za-z_][\\w.-]*:RDF\\b.*")) {
        return Optional.of(KnowledgeFormat.RDF_XML);
      }
      if (body.startsWith("<Ontology") || body.matches("(?s)<[A-Za-z_][\\w.-]*:Ontology\\b.*")) {
        return Optional.of(KnowledgeFormat.OWL_XML);
      }
      return Optional.of(KnowledgeFormat.RDF_XML);
    }
    if (trimmed.startsWith("{") || trimmed.startsWith("[")) {
      return Optional.of(KnowledgeFormat.JSON_LD);
    }
    String code = LINE_COMMENT.matcher(head).replaceAll("").strip();
    if (code.startsWith("Prefix(") || code.startsWith("Ontology(") || code.matches("(?s)^Prefix\\s*\\(.*")) {
      return Optional.of(KnowledgeFormat.OWL_FUNCTIONAL);
    }
    if (code.matches("(?s)^(Prefix|Ontology|Class|ObjectProperty|DataProperty|Individual|Import)\\s*:.*")) {
      return Optional.of(KnowledgeFormat.MANCHESTER);
    }
    if (code.matches("(?s)^(@prefix|@base|PREFIX|BASE)\\b.*")) {
      return Optional.of(KnowledgeFormat.TURTLE);
    }
    if (code.startsWith("<") || code.startsWith("_:")) {
      return Optional.of(code.lines().allMatch(FormatSniffer::isNTriplesLine)
          ? KnowledgeFormat.N_TRIPLES
          : KnowledgeFormat.TURTLE);
    }
    return Optional.empty();
  }

  private static boolean looksLikeXmlElement(String s) {
    return s.length() > 1 && s.charAt(0) == '<' && Character.isLetter(s.charAt(1)) && !s.matches("(?s)^<[^>\\s]*>\\s.*");
  }

  private static boolean isNTriplesLine(String line) {
    String l = line.strip();
    return l.isEmpty() || l.startsWith("#") || ((l.startsWith("<") || l.startsWith("_:")) && l.endsWith("."));
  }
}
