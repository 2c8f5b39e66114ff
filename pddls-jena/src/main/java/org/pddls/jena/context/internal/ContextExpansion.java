package org.pddls.jena.context.internal;

import static org.pddls.jena.context.internal.JsonValues.JSON;

import com.apicatalog.jsonld.JsonLdError;
import com.apicatalog.jsonld.JsonLdErrorCode;
import com.apicatalog.jsonld.JsonLdOptions;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.apache.jena.rfc3986.IRIParseException;
import org.apache.jena.rfc3986.RFC3986;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TermMapping;
import org.pddls.jena.context.Catalog;
import org.pddls.jena.context.ContextException;
import org.pddls.jena.context.ContextSettings;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.NameKey;
import org.pddls.jena.context.SymbolKind.Rule;
import org.pddls.jena.json.PddlJson;

/**
 * One resolution: checks the PDDLS contexts, loads their references, translates them to one JSON-LD
 * {@code @context} (later scopes override earlier ones), expands every name in one processor call, and
 * checks what came back.
 */
public final class ContextExpansion {

  private final ContextSettings settings;
  private final Catalog catalog;
  private final DiagnosticCollector diagnostics;
  private final Map<String, String> invalidity = new HashMap<>();

  public ContextExpansion(ContextSettings settings, Catalog catalog, ErrorHandler handler) {
    this.settings = settings;
    this.catalog = catalog;
    this.diagnostics = new DiagnosticCollector(handler, 100, ContextException::new);
  }

  /**
   * @param scopes the contexts in precedence order, weakest first (domain, then problem); nulls skipped
   * @param names every declared name
   */
  public LinkedNames resolve(List<Context> scopes, List<NamedSymbol> names) {
    GuardedDocumentLoader loader = new GuardedDocumentLoader(settings, catalog);
    ReferenceWalker walker = new ReferenceWalker(loader, diagnostics);
    List<Context> usable = new ArrayList<>();
    for (Context c : scopes) {
      if (c != null) {
        usable.add(loadable(ContextChecks.check(c, diagnostics), walker));
      }
    }
    Map<String, TermMapping> mappings = new LinkedHashMap<>();
    usable.forEach(c -> c.termMappings().forEach(m -> mappings.put(m.term(), m)));
    Set<String> terms = new HashSet<>(mappings.keySet());
    terms.addAll(walker.terms());
    JsonValue jsonContext = translate(usable, names, mappings.values());

    Map<String, List<String>> folded = new HashMap<>();
    for (String t : terms) {
      folded.computeIfAbsent(PddlNames.key(t), k -> new ArrayList<>()).add(t);
    }
    Map<NameKey, String> probeOf = new LinkedHashMap<>();
    Map<Rule, List<String>> probes = new EnumMap<>(Rule.class);
    for (NamedSymbol n : names) {
      String probe = probeText(n, terms, folded);
      probeOf.put(n.key(), probe);
      probes.computeIfAbsent(n.key().kind().rule(), r -> new ArrayList<>()).add(probe);
    }
    // A defined term expands the same under every rule (term lookup comes first), so a term that is also
    // a name is not probed twice: half the work when a context maps every object, as IBM's do.
    Map<String, Rule> termProbe = new HashMap<>();
    probeOf.forEach((key, probe) -> termProbe.putIfAbsent(probe, key.kind().rule()));
    for (String term : mappings.keySet()) {
      if (!term.startsWith("@") && termProbe.putIfAbsent(term, Rule.VOCABULARY) == null) {
        probes.computeIfAbsent(Rule.VOCABULARY, r -> new ArrayList<>()).add(term);
      }
    }
    probes.replaceAll((r, list) -> NameProbe.distinct(list));

    JsonLdOptions options = new JsonLdOptions(loader);
    options.setOrdered(false);
    NameProbe.Outcome outcome = NameProbe.run(jsonContext, probes, options);
    if (outcome.error() != null || outcome.crash() != null) {
      reportProcessorFailure(outcome, lastSpan(scopes));
      diagnostics.throwIfErrors();
    }
    for (TermMapping m : mappings.values()) {
      Rule rule = termProbe.get(m.term());
      if (rule != null) {
        checkTermIri(m, outcome.expanded().getOrDefault(rule, Map.of()).get(m.term()), terms);
      }
    }
    Map<NameKey, String> bindings = new LinkedHashMap<>();
    for (NamedSymbol n : names) {
      String probe = probeOf.get(n.key());
      String iri = outcome.expanded().getOrDefault(n.key().kind().rule(), Map.of()).get(probe);
      String bound = checkNameIri(n, probe, iri, mappings.containsKey(probe));
      if (bound != null) {
        bindings.put(n.key(), bound);
      }
    }
    diagnostics.throwIfErrors();
    return LinkedNames.of(bindings, jsonContext == null ? null : PddlJson.toText(jsonContext, false).strip());
  }

  /** The context without the references that could not be loaded, so the rest can still be checked. */
  private static Context loadable(Context c, ReferenceWalker walker) {
    List<ContextEntry> kept = new ArrayList<>();
    for (ContextEntry e : c.entries()) {
      if (!(e instanceof ContextReference r) || walker.walk(r, r.document().text())) {
        kept.add(e);
      }
    }
    return new Context(kept, c.span());
  }

  private static JsonValue translate(
      List<Context> usable, List<NamedSymbol> names, Iterable<TermMapping> mappings) {
    List<String> used = new ArrayList<>(names.size() + 16);
    names.forEach(n -> used.add(n.key().name()));
    for (TermMapping m : mappings) {
      used.add(m.term());
      used.add(m.iri().text());
    }
    if (usable.isEmpty()) {
      return JsonValue.EMPTY_JSON_OBJECT;
    }
    if (usable.size() == 1) {
      return ContextToJsonLd.translate(usable.get(0), used);
    }
    JsonArrayBuilder array = JSON.createArrayBuilder();
    for (Context c : usable) {
      JsonValue v = ContextToJsonLd.translate(c, used);
      if (v instanceof jakarta.json.JsonArray a) {
        a.forEach(array::add);
      } else {
        array.add(v);
      }
    }
    return array.build();
  }

  /**
   * PDDL names are case-insensitive, JSON-LD terms are not: a name that is not a term but equals exactly
   * one term ignoring case is expanded as that term, with a warning.
   */
  private String probeText(NamedSymbol n, Set<String> terms, Map<String, List<String>> folded) {
    String name = n.key().name();
    if (terms.contains(name)) {
      return name;
    }
    List<String> candidates = folded.getOrDefault(PddlNames.key(name), List.of());
    if (candidates.size() == 1) {
      diagnostics.report(
          Diagnostic.warning(
              n.span(),
              "term-case",
              n.key().kind().name().toLowerCase(Locale.ROOT) + " " + name
                  + " matches context term " + candidates.get(0) + " only ignoring case",
              "write the name as the term is written; JSON-LD terms are case-sensitive"));
      return candidates.get(0);
    }
    if (candidates.size() > 1) {
      diagnostics.report(
          Diagnostic.warning(
              n.span(),
              "term-case-ambiguous",
              name + " matches several context terms ignoring case: " + candidates,
              "write the name exactly as one of the terms"));
    }
    return name;
  }

  private void checkTermIri(TermMapping m, String iri, Set<String> terms) {
    if (iri == null || iri.startsWith("@") || iri.startsWith("_:")) {
      return;
    }
    SourceSpan at = m.iri().span().isKnown() ? m.iri().span() : m.span();
    String text = m.iri().text();
    String prefix = Iris.compactPrefix(text);
    if (prefix != null && iri.equals(text) && !knownScheme(prefix)) {
      diagnostics.report(undefinedPrefix(at, prefix, text, terms.contains(prefix)));
    } else if (!Iris.hasScheme(iri)) {
      diagnostics.report(
          Diagnostic.error(
              at,
              "relative-iri",
              "IRI \"" + text + "\" of term " + m.term() + " is relative",
              "write an absolute IRI or a compact IRI with a defined prefix (a term's IRI is not"
                  + " resolved against @base; @vocab applies)"));
    } else {
      String why = invalid(iri);
      if (why != null) {
        diagnostics.report(
            Diagnostic.error(
                at, "invalid-iri", "term " + m.term() + " expands to an invalid IRI " + iri + ": " + why, ""));
      }
    }
  }

  /** The IRI a name is bound to, or null; reports a name that is itself a compact IRI gone wrong. */
  private String checkNameIri(NamedSymbol n, String probe, String iri, boolean isTerm) {
    if (iri == null || iri.startsWith("@") || iri.startsWith("_:") || !Iris.hasScheme(iri)) {
      return null;
    }
    String prefix = Iris.compactPrefix(probe);
    if (!isTerm && prefix != null && iri.equals(probe) && !knownScheme(prefix)) {
      diagnostics.report(undefinedPrefix(n.span(), prefix, probe, false));
      return null;
    }
    String why = invalid(iri);
    if (why != null) {
      if (!isTerm) {
        diagnostics.report(
            Diagnostic.error(
                n.span(), "invalid-iri", n.key().name() + " expands to an invalid IRI " + iri + ": " + why,
                ""));
      }
      return null;
    }
    return iri;
  }

  private boolean knownScheme(String prefix) {
    return settings.knownSchemes().contains(prefix.toLowerCase(Locale.ROOT));
  }

  private static Diagnostic undefinedPrefix(SourceSpan at, String prefix, String text, boolean isTerm) {
    String hint =
        isTerm
            ? "term " + prefix + " is defined but JSON-LD does not use it as a prefix: in a referenced"
                + " context give it an IRI ending in / # : ? [ ] @ or \"@prefix\": true"
            : "define it in the :context (e.g. " + prefix + " - http://example.org/" + prefix
                + "#), or add " + prefix + " to the known IRI schemes if it is one";
    return Diagnostic.error(
        at, "undefined-prefix", "undefined prefix " + prefix + " in " + text, hint);
  }

  /** Why an expanded IRI is not one by RFC 3986/3987 syntax, or null; each distinct IRI is parsed once. */
  private String invalid(String iri) {
    return invalidity.computeIfAbsent(
        iri,
        s -> {
          try {
            RFC3986.checkSyntax(s);
            return "";
          } catch (IRIParseException e) {
            return e.getMessage();
          }
        })
        .transform(why -> why.isEmpty() ? null : why);
  }

  private void reportProcessorFailure(NameProbe.Outcome outcome, SourceSpan at) {
    JsonLdError e = outcome.error();
    String code =
        e == null ? "jsonld-failure" : "jsonld-" + e.getCode().name().toLowerCase(Locale.ROOT).replace('_', '-');
    String message = e == null ? String.valueOf(outcome.crash().getMessage()) : e.getMessage();
    if (causedBy(e, JsonLdErrorCode.CONTEXT_OVERFLOW)) {
      diagnostics.report(ReferenceWalker.chainTooLong(at, ""));
      return;
    }
    if (e != null && e.getCode() == JsonLdErrorCode.LOADING_REMOTE_CONTEXT_FAILED) {
      // JSON-LD calls every referenced context "remote", local files too.
      message = "a context document it references could not be loaded" + innerMessage(e);
    }
    diagnostics.report(
        Diagnostic.error(
            at,
            code,
            "the JSON-LD 1.1 processor rejects the context: " + message,
            "check the :context and the context documents it references"));
  }

  private static boolean causedBy(Throwable e, JsonLdErrorCode code) {
    for (Throwable t = e; t != null; t = t.getCause() == t ? null : t.getCause()) {
      if (t instanceof JsonLdError j && j.getCode() == code) {
        return true;
      }
    }
    return false;
  }

  /** The message of the failure underneath Titanium's generic one, if there is one. */
  private static String innerMessage(JsonLdError e) {
    for (Throwable t = e.getCause(); t != null; t = t.getCause() == t ? null : t.getCause()) {
      if (t.getMessage() != null && !t.getMessage().isBlank()) {
        return ": " + t.getMessage();
      }
    }
    return "";
  }

  private static SourceSpan lastSpan(List<Context> scopes) {
    SourceSpan span = SourceSpan.NONE;
    for (Context c : scopes) {
      if (c != null) {
        span = c.span();
      }
    }
    return span;
  }
}
