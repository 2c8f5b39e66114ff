package org.pddls.core.check.internal;

import java.util.ArrayDeque;
import java.util.Collection;
import java.util.Deque;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.model.PddlNames;

/** The requirements in force for a document, closed under the implications of PDDL 1.2-3.1. */
final class Requirements {

  static final String STRIPS = ":strips";
  static final String TYPING = ":typing";
  static final String NEGATIVE_PRECONDITIONS = ":negative-preconditions";
  static final String DISJUNCTIVE_PRECONDITIONS = ":disjunctive-preconditions";
  static final String EQUALITY = ":equality";
  static final String EXISTENTIAL_PRECONDITIONS = ":existential-preconditions";
  static final String UNIVERSAL_PRECONDITIONS = ":universal-preconditions";
  static final String QUANTIFIED_PRECONDITIONS = ":quantified-preconditions";
  static final String CONDITIONAL_EFFECTS = ":conditional-effects";
  static final String FLUENTS = ":fluents";
  static final String NUMERIC_FLUENTS = ":numeric-fluents";
  static final String OBJECT_FLUENTS = ":object-fluents";
  static final String ADL = ":adl";
  static final String DURATIVE_ACTIONS = ":durative-actions";
  static final String DERIVED_PREDICATES = ":derived-predicates";
  static final String TIMED_INITIAL_LITERALS = ":timed-initial-literals";
  static final String PREFERENCES = ":preferences";
  static final String CONSTRAINTS = ":constraints";
  static final String ACTION_COSTS = ":action-costs";

  private static final Map<String, List<String>> IMPLIES =
      Map.of(
          ADL,
          List.of(
              STRIPS,
              TYPING,
              NEGATIVE_PRECONDITIONS,
              DISJUNCTIVE_PRECONDITIONS,
              EQUALITY,
              QUANTIFIED_PRECONDITIONS,
              CONDITIONAL_EFFECTS),
          QUANTIFIED_PRECONDITIONS,
          List.of(EXISTENTIAL_PRECONDITIONS, UNIVERSAL_PRECONDITIONS),
          FLUENTS,
          List.of(NUMERIC_FLUENTS, OBJECT_FLUENTS));

  /** Every requirement flag of PDDL 1.2 to 3.1 and PDDLS's {@code :semantics} (which implies nothing). */
  private static final Set<String> KNOWN =
      Set.of(
          STRIPS, TYPING, NEGATIVE_PRECONDITIONS, DISJUNCTIVE_PRECONDITIONS, EQUALITY,
          EXISTENTIAL_PRECONDITIONS, UNIVERSAL_PRECONDITIONS, QUANTIFIED_PRECONDITIONS,
          CONDITIONAL_EFFECTS, FLUENTS, NUMERIC_FLUENTS, OBJECT_FLUENTS, ADL, DURATIVE_ACTIONS,
          DERIVED_PREDICATES, TIMED_INITIAL_LITERALS, PREFERENCES, CONSTRAINTS, ACTION_COSTS,
          ":duration-inequalities", ":continuous-effects", ":semantics", ":domain-axioms",
          ":subgoals-through-axioms", ":safety-constraints", ":expression-evaluation",
          ":open-world", ":true-negation", ":ucpop", ":action-expansions", ":foreach-expansions",
          ":dag-expansions", ":insertion");

  private final Set<String> closure = new HashSet<>();

  Requirements(Collection<String> declared) {
    Deque<String> todo = new ArrayDeque<>();
    declared.forEach(r -> todo.add(normalize(r)));
    while (!todo.isEmpty()) {
      String r = todo.pop();
      if (closure.add(r)) {
        todo.addAll(IMPLIES.getOrDefault(r, List.of()));
      }
    }
  }

  boolean has(String requirement) {
    return closure.contains(requirement);
  }

  boolean hasAny(String... requirements) {
    for (String r : requirements) {
      if (has(r)) {
        return true;
      }
    }
    return false;
  }

  static boolean isKnown(String requirement) {
    return KNOWN.contains(normalize(requirement));
  }

  static String normalize(String requirement) {
    String key = PddlNames.key(requirement);
    return key.startsWith(":") ? key : ":" + key;
  }
}
