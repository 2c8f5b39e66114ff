package org.pddls.reasoning.kb.internal;

import java.nio.charset.StandardCharsets;
import java.util.Optional;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * Refuses a knowledge document nested deeper than {@link #MAX_DEPTH} before any parser sees it: RIOT,
 * Titanium and the OWL API parse nesting by recursion, and tens of thousands of levels overflow the stack.
 * Counts what nests in each syntax (Turtle's {@code [ ]} and {@code ( )}, JSON's {@code { }} and {@code [ ]},
 * OWL functional and Manchester {@code ( )}, XML elements), outside strings, IRIs and comments, and gives the
 * position of the first bracket too deep. Hand-written knowledge nests a few levels; a long RDF list written
 * {@code ( a b c ... )} is one level.
 */
public final class NestingDepth {

  /** The deepest nesting read; documented in the module README. */
  public static final int MAX_DEPTH = 1000;

  private NestingDepth() {}

  /** The refusal, or empty when the document may be parsed. */
  static Optional<Diagnostic> check(DocumentInput in, KnowledgeFormat format) {
    String text = format == KnowledgeFormat.RDF_XML || format == KnowledgeFormat.OWL_XML
        ? XmlText.head(in.content(), Integer.MAX_VALUE)
        : new String(in.content(), StandardCharsets.UTF_8);
    int at = switch (format) {
      case RDF_XML, OWL_XML -> xml(text);
      case JSON_LD -> brackets(text, "{[", "}]", false, false);
      case OWL_FUNCTIONAL, MANCHESTER -> brackets(text, "(", ")", true, true);
      default -> brackets(text, "[(", "])", true, true);
    };
    if (at < 0) {
      return Optional.empty();
    }
    int[] position = lineAndColumn(text, at);
    return Optional.of(Diagnostic.error(SourceSpan.at(in.name(), position[0], position[1]), "kb-too-deep",
        "nested deeper than " + MAX_DEPTH + " levels: refused before parsing",
        "flatten the nesting (name the inner nodes) or split the document"));
  }

  /**
   * The offset of the first bracket of a SPARQL query's text ({@code ( { [}) beyond the limit, or -1: ARQ
   * parses by recursion too, and its parser turns the overflow into an error with no position.
   */
  public static int sparql(String text) {
    return brackets(text, "({[", ")}]", true, true);
  }

  /** The offset of the first opening bracket beyond the limit, or -1. */
  private static int brackets(String s, String open, String close, boolean iris, boolean hashComments) {
    int depth = 0;
    int n = s.length();
    for (int i = 0; i < n; i++) {
      char c = s.charAt(i);
      if (c == '"' || c == '\'') {
        i = skipString(s, i, c);
      } else if (iris && c == '<') {
        int end = s.indexOf('>', i + 1);
        int space = indexOfWhitespace(s, i + 1, end < 0 ? n : end);
        if (end > 0 && space < 0) {
          i = end;
        }
      } else if (hashComments && c == '#') {
        int end = s.indexOf('\n', i);
        i = end < 0 ? n : end;
      } else if (open.indexOf(c) >= 0) {
        if (++depth > MAX_DEPTH) {
          return i;
        }
      } else if (close.indexOf(c) >= 0 && depth > 0) {
        depth--;
      }
    }
    return -1;
  }

  private static int indexOfWhitespace(String s, int from, int to) {
    for (int i = from; i < to; i++) {
      if (Character.isWhitespace(s.charAt(i))) {
        return i;
      }
    }
    return -1;
  }

  /** The index of the closing quote of the string opening at {@code i} (long strings too), or the end. */
  private static int skipString(String s, int i, char q) {
    int n = s.length();
    boolean isLong = i + 2 < n && s.charAt(i + 1) == q && s.charAt(i + 2) == q;
    int j = isLong ? i + 3 : i + 1;
    while (j < n) {
      char c = s.charAt(j);
      if (c == '\\') {
        j += 2;
        continue;
      }
      if (c == q) {
        if (!isLong) {
          return j;
        }
        if (j + 2 < n && s.charAt(j + 1) == q && s.charAt(j + 2) == q) {
          return j + 2;
        }
      } else if (c == '\n' && !isLong) {
        return j;
      }
      j++;
    }
    return n;
  }

  /** XML element depth: start tags open, end tags and empty-element tags close. */
  private static int xml(String s) {
    int depth = 0;
    int n = s.length();
    int i = 0;
    while (i < n) {
      int lt = s.indexOf('<', i);
      if (lt < 0 || lt + 1 >= n) {
        return -1;
      }
      char next = s.charAt(lt + 1);
      if (s.startsWith("<!--", lt)) {
        int end = s.indexOf("-->", lt + 4);
        i = end < 0 ? n : end + 3;
      } else if (s.startsWith("<![CDATA[", lt)) {
        int end = s.indexOf("]]>", lt + 9);
        i = end < 0 ? n : end + 3;
      } else if (next == '?' || next == '!') {
        int end = s.indexOf('>', lt + 2);
        i = end < 0 ? n : end + 1;
      } else if (next == '/') {
        depth = Math.max(0, depth - 1);
        int end = s.indexOf('>', lt + 2);
        i = end < 0 ? n : end + 1;
      } else {
        int end = tagEnd(s, lt + 1);
        boolean empty = end > 0 && s.charAt(end - 1) == '/';
        if (!empty && ++depth > MAX_DEPTH) {
          return lt;
        }
        i = end < 0 ? n : end + 1;
      }
    }
    return -1;
  }

  /** The index of the {@code >} ending the tag that starts before {@code i}, outside attribute values. */
  private static int tagEnd(String s, int i) {
    int n = s.length();
    char quote = 0;
    for (int j = i; j < n; j++) {
      char c = s.charAt(j);
      if (quote != 0) {
        if (c == quote) {
          quote = 0;
        }
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        return j;
      }
    }
    return -1;
  }

  /** The 1-based line and column of {@code offset} in {@code text}. */
  public static int[] lineAndColumn(String text, int offset) {
    int line = 1;
    int column = 1;
    for (int i = 0; i < offset; i++) {
      if (text.charAt(i) == '\n') {
        line++;
        column = 1;
      } else {
        column++;
      }
    }
    return new int[] {line, column};
  }
}
