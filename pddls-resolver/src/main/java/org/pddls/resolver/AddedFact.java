package org.pddls.resolver;

import java.util.List;
import org.pddls.core.model.Atom;
import org.pddls.reasoning.pipeline.Provenance;

/**
 * A fact the resolver added to {@code :init}: the atom as written in the output, the IRIs it stands for,
 * where it came from, and whether an action of the domain changes its predicate (then it is an initial-state
 * fact only; otherwise it is static).
 */
public record AddedFact(
    Atom atom, String predicateIri, List<String> argumentIris, Provenance provenance, boolean dynamic) {
  public AddedFact {
    argumentIris = List.copyOf(argumentIris);
  }
}
