package org.pddls.bench.planner;

import java.io.IOException;
import java.nio.file.Path;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.UnsupportedFeatureException;
import org.pddls.planner.validate.PlanValidator;
import org.pddls.planner.validate.ValidationReport;

/**
 * Turns a planner's answer into an {@link Attempt}: a plan is checked by VAL on the corpus files (the
 * verdict that counts) and by our own validator on the parsed models (its cost goes in the table, and a
 * disagreement with VAL is noted).
 */
final class Referee {

  private final ValCheck val;
  private final PlanValidator own = PlanValidator.create();

  Referee(ValCheck val) {
    this.val = val;
  }

  Attempt judge(PlanningResult result, double nanos, Path domainFile, Path problemFile, Domain domain,
      Problem problem) throws IOException, InterruptedException {
    if (result instanceof PlanningResult.NoPlan none) {
      Attempt.Status status = switch (none.reason()) {
        case TIME_LIMIT -> Attempt.Status.TIMEOUT;
        case MEMORY_LIMIT -> Attempt.Status.MEMORY;
        case UNSOLVABLE -> Attempt.Status.UNSOLVABLE;
        case INCOMPLETE -> Attempt.Status.NO_PLAN;
      };
      return Attempt.failed(status, nanos, none.explanation(), none.statistics());
    }
    var plan = ((PlanningResult.Solved) result).plan();
    ValCheck.Result verdict = val.check(domainFile, problemFile, plan);
    Attempt.Verdict ownVerdict;
    double cost = Double.NaN;
    String ownNote = "";
    try {
      ValidationReport report = own.validate(domain, problem, plan);
      ownVerdict = report.valid() ? Attempt.Verdict.VALID : Attempt.Verdict.REJECTED;
      cost = report.cost();
      ownNote = report.valid() ? "" : "our validator: " + report.describe();
    } catch (UnsupportedFeatureException e) {
      ownVerdict = Attempt.Verdict.UNKNOWN;
      ownNote = "our validator: " + e.getMessage();
    }
    Attempt.Status status = switch (verdict.verdict()) {
      case VALID -> Attempt.Status.SOLVED;
      case REJECTED -> Attempt.Status.INVALID;
      // No verdict is no proof of validity: not counted as solved.
      case NONE, UNKNOWN -> Attempt.Status.UNCHECKED;
    };
    String note = String.join("; ", java.util.stream.Stream.of(verdict.reason(), ownNote)
        .filter(s -> !s.isEmpty()).toList());
    if (ownVerdict != Attempt.Verdict.UNKNOWN && verdict.verdict() != Attempt.Verdict.UNKNOWN
        && (ownVerdict == Attempt.Verdict.VALID) != (verdict.verdict() == Attempt.Verdict.VALID)) {
      note = "VAL and our validator disagree" + (note.isEmpty() ? "" : ": " + note);
    }
    return new Attempt(status, nanos, plan.length(), cost, verdict.verdict(), ownVerdict, note, result.statistics());
  }
}
