package org.pddls.resolver;

import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.jena.context.LinkedNames;

/**
 * What one resolution gives: a plain PDDL domain and problem (no {@code :context}, no {@code :semantics},
 * requirements adjusted to what is used) and the report of every added fact, filled type and unification.
 * Added facts are also in {@code problem().init()}, after the problem's own facts, in a stable order.
 * {@code names} binds the output's names (after merging and unification) to their IRIs: what a plan over the
 * output needs to name its actions and objects by IRI.
 */
public record Resolution(
    Domain domain,
    Problem problem,
    List<AddedFact> addedFacts,
    List<FilledType> filledTypes,
    List<Unification> unifications,
    List<String> importedObjects,
    LinkedNames names) {
  public Resolution {
    addedFacts = List.copyOf(addedFacts);
    filledTypes = List.copyOf(filledTypes);
    unifications = List.copyOf(unifications);
    importedObjects = List.copyOf(importedObjects);
    Objects.requireNonNull(names, "names");
  }

  /** A resolution whose output names have no IRIs. */
  public Resolution(Domain domain, Problem problem, List<AddedFact> addedFacts, List<FilledType> filledTypes,
      List<Unification> unifications, List<String> importedObjects) {
    this(domain, problem, addedFacts, filledTypes, unifications, importedObjects,
        LinkedNames.of(Map.of()));
  }

  /** The added facts of predicates no action changes (true throughout any plan). */
  public List<AddedFact> staticFacts() {
    return addedFacts.stream().filter(f -> !f.dynamic()).toList();
  }

  /** The added facts of predicates some action adds or deletes (true in the initial state only). */
  public List<AddedFact> dynamicFacts() {
    return addedFacts.stream().filter(AddedFact::dynamic).toList();
  }
}
