package org.pddls.planner.internal.ground;

import org.pddls.core.model.DerivedStrata;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TimedLiteral;

/**
 * Refuses, before any work, what the embedded planner does not plan, and derived predicates that have
 * no meaning (not stratified). Features nested in formulas
 * (preferences, timed conditions, object fluents as terms) are refused where the normalizer meets them.
 */
final class FeatureGuard {

  private FeatureGuard() {}

  static void check(Domain domain, Problem problem) {
    for (Structure s : domain.structures()) {
      if (s instanceof DurativeAction) {
        throw Unsupported.durative();
      }
    }
    DerivedStrata.of(domain).offender().ifPresent(rule -> {
      throw Unsupported.notStratified(rule);
    });
    for (FunctionDeclaration f : domain.functions()) {
      if (!f.isNumeric()) {
        throw Unsupported.objectFluents();
      }
    }
    if (domain.constraints() != null || problem.constraints() != null) {
      throw Unsupported.constraints();
    }
    for (InitElement e : problem.init()) {
      if (e instanceof TimedLiteral) {
        throw Unsupported.timedLiterals();
      }
    }
    if (problem.metric() != null && mentionsViolation(problem.metric().expression())) {
      throw Unsupported.preferences();
    }
  }

  private static boolean mentionsViolation(org.pddls.core.model.NumericExpression e) {
    if (e instanceof IsViolated) {
      return true;
    }
    return e instanceof org.pddls.core.model.Arithmetic a
        && a.operands().stream().anyMatch(FeatureGuard::mentionsViolation);
  }
}
