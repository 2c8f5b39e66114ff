package org.pddls.reasoning.cp;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.apache.jena.graph.Node;

/**
 * What the caller knows of a conditional predicate: its IRI, its arity (from the PDDL declaration) and,
 * optionally, the candidate individuals of each argument position (the problem's objects whose types fit the
 * parameter's type). Rules are checked against the arity; pair shapes are only evaluated over candidates.
 *
 * @param iri the predicate IRI
 * @param arity the number of arguments, or {@link #UNKNOWN_ARITY} (then SELECT rules give it)
 * @param candidates per argument position the candidate individuals, or empty when not known
 */
public record PredicateSignature(String iri, int arity, List<List<Node>> candidates) {

  public static final int UNKNOWN_ARITY = -1;

  public PredicateSignature {
    Objects.requireNonNull(iri, "iri");
    if (arity < UNKNOWN_ARITY) {
      throw new IllegalArgumentException("arity " + arity);
    }
    List<List<Node>> copy = new ArrayList<>();
    for (List<Node> position : candidates) {
      copy.add(List.copyOf(position));
    }
    candidates = List.copyOf(copy);
    if (!candidates.isEmpty() && candidates.size() != arity) {
      throw new IllegalArgumentException(
          "candidates for " + candidates.size() + " positions, arity " + arity + " of <" + iri + ">");
    }
  }

  public static PredicateSignature of(String iri, int arity) {
    return new PredicateSignature(iri, arity, List.of());
  }

  public static PredicateSignature unknownArity(String iri) {
    return new PredicateSignature(iri, UNKNOWN_ARITY, List.of());
  }

  /** The same predicate with candidate individuals for each argument position (their count is the arity). */
  public static PredicateSignature withCandidates(String iri, List<List<Node>> candidates) {
    return new PredicateSignature(iri, candidates.size(), candidates);
  }

  public boolean hasArity() {
    return arity != UNKNOWN_ARITY;
  }

  public boolean hasCandidates() {
    return !candidates.isEmpty();
  }
}
