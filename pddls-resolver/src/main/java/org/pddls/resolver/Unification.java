package org.pddls.resolver;

import java.util.List;

/**
 * Names that denote one thing ("symbols reasoned to be mapped to a same IRI ... are renamed to be a unified
 * name"): bound to the same IRI, or to IRIs the reasoner proves equivalent ({@code owl:equivalentClass},
 * {@code owl:equivalentProperty}, {@code owl:sameAs}). All of {@code names} are written {@code unifiedName}.
 *
 * @param kind what the names are: type, predicate, function, action, constant or object
 * @param reason {@code same IRI}, or the OWL axiom that made them equivalent
 */
public record Unification(String kind, String unifiedName, List<String> names, List<String> iris, String reason) {
  public Unification {
    names = List.copyOf(names);
    iris = List.copyOf(iris);
  }
}
