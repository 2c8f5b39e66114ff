package org.pddls.planner.validate.internal;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.Action;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TypedName;
import org.pddls.planner.UnsupportedFeatureException;

/**
 * The names of one domain and problem as ids: objects (problem objects and domain constants) with their
 * types, predicates, functions and actions. Built once per validation; refuses, before any step runs,
 * the features the validator does not evaluate.
 */
final class Model {
  /** The function whose final value is a plan's cost under {@code :action-costs}. */
  static final String TOTAL_COST = "total-cost";

  final NameIds objects = new NameIds();
  final NameIds predicates = new NameIds();
  final NameIds functions = new NameIds();
  final TypeTable types;
  private final Map<String, Action> actions = new HashMap<>();
  private final Map<String, FunctionDeclaration> functionDeclarations = new HashMap<>();
  final List<DerivedPredicate> derived;

  Model(Domain domain, Problem problem) {
    refuseUnsupported(domain, problem);
    types = new TypeTable(domain.types());
    declareObjects(domain.constants());
    declareObjects(problem.objects());
    domain.predicates().forEach(p -> predicates.intern(p.name()));
    for (FunctionDeclaration function : domain.functions()) {
      functions.intern(function.name());
      functionDeclarations.put(PddlNames.key(function.name()), function);
    }
    for (Action action : domain.actions()) {
      actions.putIfAbsent(PddlNames.key(action.name()), action);
    }
    derived = domain.structures().stream()
        .filter(DerivedPredicate.class::isInstance).map(DerivedPredicate.class::cast).toList();
    derived.forEach(d -> predicates.intern(d.predicate()));
  }

  private void declareObjects(List<TypedName> declarations) {
    for (TypedName declaration : declarations) {
      types.declare(objects.intern(declaration.name()), declaration.type());
    }
  }

  private static void refuseUnsupported(Domain domain, Problem problem) {
    for (Structure structure : domain.structures()) {
      if (structure instanceof DurativeAction durative) {
        throw new UnsupportedFeatureException(":durative-actions", "the plan validator validates "
            + "sequential plans only; durative action '" + durative.name() + "' needs a temporal "
            + "validator such as VAL's Validate");
      }
    }
    if (domain.constraints() != null || problem.constraints() != null) {
      throw new UnsupportedFeatureException(":constraints",
          "the plan validator does not evaluate trajectory constraints (:constraints)");
    }
    for (FunctionDeclaration function : domain.functions()) {
      if (!function.isNumeric()) {
        throw new UnsupportedFeatureException(":object-fluents",
            "the plan validator does not evaluate object fluents such as '" + function.name() + "'");
      }
    }
  }

  /** The action named {@code name} (any case), or null. */
  Action action(String name) {
    return actions.get(PddlNames.key(name));
  }

  boolean declaresFunction(String name) {
    return functionDeclarations.containsKey(PddlNames.key(name));
  }

  String objectName(int id) {
    return objects.spelling(id);
  }
}
