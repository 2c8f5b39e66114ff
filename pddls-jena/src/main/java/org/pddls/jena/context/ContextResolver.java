package org.pddls.jena.context;

import com.apicatalog.jsonld.JsonLdOptions;
import com.apicatalog.jsonld.loader.DocumentLoader;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Context;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.TermMapping;
import org.pddls.jena.context.internal.GuardedDocumentLoader;
import org.pddls.jena.context.internal.NameSets;
import org.pddls.jena.context.internal.NamedSymbol;
import org.pddls.jena.context.internal.ContextExpansion;

/**
 * Gives the names of PDDLS domains and problems their IRIs, with the meaning of JSON-LD 1.1: the
 * {@code :context} is translated to a JSON-LD {@code @context} and Titanium (Jena's JSON-LD 1.1 processor)
 * expands every name. Thread-safe and reusable; each call reads the catalog's documents afresh; the last
 * few resolutions of contexts without references (term mappings only) that reported nothing are remembered,
 * and an equal question is answered from memory.
 *
 * <p>Errors (undefined prefix, invalid IRI, conflicting redefinition, cyclic or refused reference) are
 * reported to the handler at the line and column of the mapping or reference, then a {@link
 * ContextException} is thrown.
 */
public final class ContextResolver {

  private static final int REMEMBERED = 8;

  private final ContextSettings settings;
  private final Catalog catalog;
  // Least recently used first; see resolve(List, List, ErrorHandler).
  private final Map<List<Object>, LinkedNames> recent = new LinkedHashMap<>(16, 0.75f, true) {
    @Override
    protected boolean removeEldestEntry(Map.Entry<List<Object>, LinkedNames> eldest) {
      return size() > REMEMBERED;
    }
  };

  private ContextResolver(ContextSettings settings) {
    this.settings = settings;
    this.catalog = settings.catalog() == null ? Catalog.empty() : Catalog.read(settings.catalog());
  }

  /** @throws ContextException if the settings' catalog cannot be read */
  public static ContextResolver create(ContextSettings settings) {
    return new ContextResolver(settings);
  }

  public static ContextResolver create() {
    return new ContextResolver(ContextSettings.DEFAULT);
  }

  public ContextSettings settings() {
    return settings;
  }

  /** The names of a domain, by the domain's context alone. */
  public LinkedNames resolve(Domain domain, ErrorHandler handler) {
    return resolve(Arrays.asList(domain.context()), NameSets.of(domain, null), handler);
  }

  /**
   * The names of a problem and of its domain (null if unknown): the context is {@code [domain's, problem's]},
   * so the problem's mappings override the domain's.
   */
  public LinkedNames resolve(Problem problem, Domain domain, ErrorHandler handler) {
    return resolve(Arrays.asList(domain == null ? null : domain.context(), problem.context()),
        NameSets.of(domain, problem), handler);
  }

  /**
   * Resolves, or answers from the few last resolutions of equal self-contained contexts (term mappings only:
   * a reference's document may have changed since) and equal declared names, when those reported nothing
   * (so that an answer from memory never hides a diagnostic, nor shows one at a stale position). A robot's
   * control loop resolves the same domain and a problem whose objects did not change again and again: a
   * sixth of a warm resolution of the paper's pegs and holes went to resolving the same names.
   */
  private LinkedNames resolve(List<Context> scopes, List<NamedSymbol> names, ErrorHandler handler) {
    boolean selfContained = scopes.stream().allMatch(
        c -> c == null || c.entries().stream().allMatch(e -> e instanceof TermMapping));
    List<Object> key = selfContained ? List.of(scopes, names) : null;
    if (key != null) {
      synchronized (recent) {
        LinkedNames known = recent.get(key);
        if (known != null) {
          return known;
        }
      }
    }
    int[] reported = {0};
    LinkedNames resolved = new ContextExpansion(settings, catalog, d -> {
      reported[0]++;
      handler.report(d);
    }).resolve(scopes, names);
    if (key != null && reported[0] == 0) {
      synchronized (recent) {
        recent.put(key, resolved);
      }
    }
    return resolved;
  }

  /**
   * A Titanium document loader with this resolver's policy (catalog, allowed folders, https prefixes; denies
   * everything else). Give it to every JSON-LD processing, e.g. {@code new JsonLdOptions(loader)}.
   */
  public DocumentLoader documentLoader() {
    return new GuardedDocumentLoader(settings, catalog);
  }

  /** Fresh Titanium options with {@link #documentLoader()}; fresh because Jena sets the base on them. */
  public JsonLdOptions jsonLdOptions() {
    return new JsonLdOptions(documentLoader());
  }

  /**
   * A Jena context for {@code RDFParser.context(...)} that makes Jena's JSON-LD 1.1 reader load documents
   * through {@link #documentLoader()} only. Make a new one per parse.
   */
  public org.apache.jena.sparql.util.Context jenaContext() {
    org.apache.jena.sparql.util.Context c = new org.apache.jena.sparql.util.Context();
    c.set(org.apache.jena.riot.lang.LangJSONLD11.JSONLD_OPTIONS, jsonLdOptions());
    return c;
  }
}
