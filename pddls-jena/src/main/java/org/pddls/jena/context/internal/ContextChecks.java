package org.pddls.jena.context.internal;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.TermMapping;

/**
 * What can be said of one PDDLS context before any JSON-LD processing, so that it is said at the right line
 * and column (the processor's own errors do not name the term): characters no IRI may hold, a term defined
 * twice with different IRIs, keywords PDDLS cannot give a value, relative references without a location.
 * Returns the context that is fit for the processor: bad mappings left out, references made absolute.
 */
final class ContextChecks {

  /** Keywords a {@code term - IRI} mapping may set: the others take non-IRI values. */
  private static final Set<String> KEYWORDS = Set.of("@vocab", "@base", "@language", "@direction", "@import");

  private static final String ILLEGAL = "<>\"{}|\\^`";

  private ContextChecks() {}

  static Context check(Context c, ErrorHandler handler) {
    List<ContextEntry> kept = new ArrayList<>();
    Map<String, TermMapping> seen = new HashMap<>();
    for (ContextEntry e : c.entries()) {
      if (e instanceof TermMapping m) {
        if (mappingOk(m, seen, handler)) {
          kept.add(m);
        }
      } else if (e instanceof ContextReference r) {
        ContextReference absolute = absolute(r, c, handler);
        if (absolute != null) {
          kept.add(absolute);
        }
      }
    }
    return new Context(kept, c.span());
  }

  private static boolean mappingOk(TermMapping m, Map<String, TermMapping> seen, ErrorHandler handler) {
    String term = m.term();
    if (term.startsWith("@") && !KEYWORDS.contains(term)) {
      handler.report(
          Diagnostic.error(
              m.span(),
              "context-keyword",
              "keyword " + term + " cannot be set in a PDDLS :context",
              "PDDLS can set " + String.join(", ", KEYWORDS.stream().sorted().toList())));
      return false;
    }
    String bad = illegalCharacter(m.iri());
    if (bad != null) {
      handler.report(
          Diagnostic.error(
              m.iri().span().isKnown() ? m.iri().span() : m.span(),
              "invalid-iri",
              "invalid IRI \"" + m.iri().text() + "\" for term " + term + ": " + bad,
              "percent-encode the character (a space is %20)"));
      return false;
    }
    TermMapping before = seen.putIfAbsent(term, m);
    if (before != null) {
      if (before.iri().text().equals(m.iri().text())) {
        handler.report(
            Diagnostic.warning(
                m.span(),
                "duplicate-term",
                "term " + term + " is mapped twice to " + m.iri().text(),
                "remove the repetition (first at " + before.span().label() + ")"));
        return false;
      }
      handler.report(
          Diagnostic.error(
              m.span(),
              "conflicting-term",
              "term " + term + " is redefined: " + m.iri().text() + " here, " + before.iri().text()
                  + " at " + before.span().label(),
              "keep one mapping; a problem's :context may override its domain's instead"));
      return false;
    }
    return true;
  }

  private static String illegalCharacter(IriRef iri) {
    String text = iri.text();
    if (text.isEmpty()) {
      return "it is empty";
    }
    for (int i = 0; i < text.length(); i++) {
      char ch = text.charAt(i);
      if (Character.isWhitespace(ch) || Character.isISOControl(ch)) {
        return "white space or control character at offset " + i;
      }
      if (ILLEGAL.indexOf(ch) >= 0) {
        return "character '" + ch + "' at offset " + i;
      }
    }
    return null;
  }

  /**
   * The reference with an absolute IRI: as written if it has a scheme, else a file name relative to the
   * folder of the file the context was read from.
   */
  private static ContextReference absolute(ContextReference r, Context c, ErrorHandler handler) {
    String bad = illegalCharacter(r.document());
    String text = r.document().text();
    if (bad != null && Iris.hasScheme(text)) {
      handler.report(
          Diagnostic.error(
              r.span(), "invalid-iri", "invalid context IRI \"" + text + "\": " + bad, ""));
      return null;
    }
    if (Iris.hasScheme(text)) {
      return r;
    }
    String file = r.span().isKnown() ? r.span().file() : c.span().file();
    if (file.isEmpty() || file.startsWith("<")) {
      handler.report(
          Diagnostic.error(
              r.span(),
              "relative-context-reference",
              "relative context reference \"" + text + "\" and no file to resolve it against",
              "write an absolute IRI, or read the PDDLS text from a file"));
      return null;
    }
    try {
      Path base = Path.of(file).toAbsolutePath().normalize().getParent();
      String uri = base.resolve(text).normalize().toUri().toString();
      return new ContextReference(new IriRef(uri, r.document().form(), r.document().span()), r.span());
    } catch (InvalidPathException e) {
      handler.report(
          Diagnostic.error(
              r.span(), "invalid-iri", "context reference \"" + text + "\" is not a file name", ""));
      return null;
    }
  }
}
