package org.pddls.jena.context;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import org.pddls.core.model.PddlNames;

/**
 * The IRIs a {@code :context} gives the names of a domain, or of a problem seen with its domain. Immutable.
 * A name the context does not map (no term, no compact or absolute IRI, no {@code @vocab}, and for instance
 * names no {@code @base}) has no IRI: {@link #iriOf} is empty.
 *
 * <p>Lookup is exact first, then ignoring case (PDDL names are case-insensitive), so that {@code Available}
 * finds the IRI bound to the declared {@code available}.
 */
public final class LinkedNames {

  private final Map<NameKey, String> bindings;
  private final Map<NameKey, String> folded;
  private final String jsonLdContext;

  private LinkedNames(Map<NameKey, String> bindings, String jsonLdContext) {
    this.bindings = Collections.unmodifiableMap(new LinkedHashMap<>(bindings));
    Map<NameKey, String> f = new LinkedHashMap<>();
    bindings.forEach((k, v) -> f.putIfAbsent(fold(k), v));
    this.folded = Collections.unmodifiableMap(f);
    this.jsonLdContext = jsonLdContext == null ? "{}" : jsonLdContext;
  }

  /** Names bound in code, from no context. */
  public static LinkedNames of(Map<NameKey, String> bindings) {
    return new LinkedNames(bindings, null);
  }

  /**
   * Names and the JSON-LD {@code @context} that gave them, as JSON text (null: no context, {@code {}}).
   */
  public static LinkedNames of(Map<NameKey, String> bindings, String jsonLdContext) {
    return new LinkedNames(bindings, jsonLdContext);
  }

  public Optional<String> iriOf(SymbolKind kind, String name) {
    NameKey key = new NameKey(kind, name);
    String iri = bindings.get(key);
    if (iri == null) {
      iri = folded.get(fold(key));
    }
    return Optional.ofNullable(iri);
  }

  /** Every name that has an IRI, in declaration order (domain first). */
  public Map<NameKey, String> bindings() {
    return bindings;
  }

  /**
   * The JSON-LD {@code @context} value that gave these IRIs: for a problem {@code [domain, problem]}, with
   * context references made absolute, as JSON text on one line. {@code {}} when there is no context.
   */
  public String jsonLdContext() {
    return jsonLdContext;
  }

  private static NameKey fold(NameKey k) {
    return new NameKey(k.kind(), PddlNames.key(k.name()));
  }

  /** Equal when they bind the same names (case kept) to the same IRIs and came from equal contexts. */
  @Override
  public boolean equals(Object o) {
    return o instanceof LinkedNames other && bindings.equals(other.bindings)
        && jsonLdContext.equals(other.jsonLdContext);
  }

  @Override
  public int hashCode() {
    return bindings.hashCode();
  }

  @Override
  public String toString() {
    return "LinkedNames" + bindings;
  }
}
