package org.pddls.jena.context;

import com.apicatalog.jsonld.JsonLdOptions;
import com.apicatalog.jsonld.loader.DocumentLoader;
import java.util.Arrays;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.jena.context.internal.Catalog;
import org.pddls.jena.context.internal.GuardedDocumentLoader;
import org.pddls.jena.context.internal.NameSets;
import org.pddls.jena.context.internal.Resolution;

/**
 * Gives the names of PDDLS domains and problems their IRIs, with the meaning of JSON-LD 1.1: the
 * {@code :context} is translated to a JSON-LD {@code @context} and Titanium (Jena's JSON-LD 1.1 processor)
 * expands every name. Thread-safe and reusable; each call reads the catalog's documents afresh.
 *
 * <p>Errors (undefined prefix, invalid IRI, conflicting redefinition, cyclic or refused reference) are
 * reported to the handler at the line and column of the mapping or reference, then a {@link
 * ContextException} is thrown.
 */
public final class ContextResolver {

  private final ContextSettings settings;
  private final Catalog catalog;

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
    return new Resolution(settings, catalog, handler)
        .resolve(Arrays.asList(domain.context()), NameSets.of(domain, null));
  }

  /**
   * The names of a problem and of its domain (null if unknown): the context is {@code [domain's, problem's]},
   * so the problem's mappings override the domain's.
   */
  public LinkedNames resolve(Problem problem, Domain domain, ErrorHandler handler) {
    return new Resolution(settings, catalog, handler)
        .resolve(
            Arrays.asList(domain == null ? null : domain.context(), problem.context()),
            NameSets.of(domain, problem));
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
