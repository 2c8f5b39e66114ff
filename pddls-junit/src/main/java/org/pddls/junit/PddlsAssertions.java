package org.pddls.junit;

import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.stream.Collectors;
import org.opentest4j.AssertionFailedError;
import org.pddls.core.model.Atom;
import org.pddls.core.model.InitElement;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanText;
import org.pddls.planner.PlanningResult;
import org.pddls.resolver.AddedFact;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.ResolutionReport;

/**
 * Assertions about {@link Scenario}s: each resolves the scenario (a resolver per knowledge set under {@link
 * PddlsExtension}, else one per call) and, where a plan is asked for, plans it with the embedded planner,
 * which validates every plan it returns. A failure is an {@link AssertionFailedError} saying what was
 * expected, what came, and why (the unreachable goal literals, the provenance of a fact), with expected and
 * actual set for an IDE's diff. Bad input (a domain that does not parse, inconsistent knowledge) fails with
 * its diagnostics, {@code FILE:LINE:COL: error: ... [code]}.
 *
 * <p>Facts are written as in PDDL, {@code "(insertable CylindricalPillar_1 CylindricalHole_4)"}, with the
 * resolved problem's names (case-insensitive).
 */
public final class PddlsAssertions {

  private PddlsAssertions() {}

  /** The scenario has a plan; returns it (validated against the resolved domain and problem). */
  public static Plan assertSolvable(Scenario scenario) {
    Resolution r = ScenarioRun.resolve(scenario);
    PlanningResult result = ScenarioRun.plan(scenario, r);
    if (result instanceof PlanningResult.Solved solved) {
      return solved.plan();
    }
    PlanningResult.NoPlan none = (PlanningResult.NoPlan) result;
    String actual = outcome(none);
    throw new AssertionFailedError("scenario " + scenario.name() + ": expected a plan, but " + actual,
        "solvable", actual);
  }

  /** The planner proves that the scenario has no plan (not merely a time limit). */
  public static void assertUnsolvable(Scenario scenario) {
    Resolution r = ScenarioRun.resolve(scenario);
    PlanningResult result = ScenarioRun.plan(scenario, r);
    if (result instanceof PlanningResult.NoPlan none && none.reason() == PlanningResult.NoPlanReason.UNSOLVABLE) {
      return;
    }
    String actual = result instanceof PlanningResult.Solved solved
        ? "solvable: a plan of " + solved.plan().length() + " steps\n" + PlanText.write(solved.plan())
        : outcome((PlanningResult.NoPlan) result);
    throw new AssertionFailedError("scenario " + scenario.name() + ": expected no plan, but " + actual,
        "unsolvable", actual);
  }

  /** The scenario has a plan of exactly {@code steps} steps (the embedded planner's plan). */
  public static Plan assertPlanLength(Scenario scenario, int steps) {
    Plan plan = assertSolvable(scenario);
    if (plan.length() != steps) {
      throw new AssertionFailedError("scenario " + scenario.name() + ": expected a plan of " + steps
          + " steps, the planner found " + plan.length() + ":\n" + PlanText.write(plan), steps, plan.length());
    }
    return plan;
  }

  /** {@code fact} is in the resolved problem's initial state (the problem's own, or added by the knowledge). */
  public static void assertResolvedFact(Scenario scenario, String fact) {
    Resolution r = ScenarioRun.resolve(scenario);
    String wanted = normalized(fact);
    if (initFacts(r).stream().noneMatch(wanted::equals)) {
      String actual = String.join("\n", initFacts(r));
      throw new AssertionFailedError("scenario " + scenario.name() + ": expected " + fact
          + " in the resolved initial state; the knowledge added " + addedSummary(r), wanted, actual);
    }
  }

  /** {@code fact} is not in the resolved problem's initial state; a failure says where it came from. */
  public static void assertNotResolvedFact(Scenario scenario, String fact) {
    Resolution r = ScenarioRun.resolve(scenario);
    String wanted = normalized(fact);
    if (initFacts(r).stream().anyMatch(wanted::equals)) {
      String why = added(r, wanted).map(f -> ResolutionReport.origin(f.provenance()))
          .orElse("asserted in the problem's :init");
      throw new AssertionFailedError("scenario " + scenario.name() + ": expected " + fact
          + " not to hold in the resolved initial state, but it does: " + why, "no " + wanted, wanted + ": " + why);
    }
  }

  /**
   * The knowledge gives {@code fact}: the resolver added it, inferred by OWL or established by a conditional
   * predicate (a fact the problem itself asserts does not count).
   */
  public static void assertEntailed(Scenario scenario, String fact) {
    Resolution r = ScenarioRun.resolve(scenario);
    String wanted = normalized(fact);
    Optional<AddedFact> found = added(r, wanted);
    if (found.isEmpty()) {
      boolean own = initFacts(r).contains(wanted);
      String actual = own ? wanted + ": asserted in the problem, not entailed by the knowledge"
          : "not entailed; the knowledge added " + addedSummary(r);
      throw new AssertionFailedError("scenario " + scenario.name() + ": expected the knowledge to entail " + fact
          + ", but " + actual, wanted, actual);
    }
  }

  /** The resolution of the scenario, for assertions of one's own. */
  public static Resolution resolve(Scenario scenario) {
    return ScenarioRun.resolve(scenario);
  }

  private static String outcome(PlanningResult.NoPlan none) {
    String reason = none.reason().name().toLowerCase(Locale.ROOT).replace('_', ' ');
    StringBuilder sb = new StringBuilder(reason).append(": ").append(none.explanation());
    if (!none.unreachableGoals().isEmpty()) {
      sb.append("; unreachable goal literals: ").append(String.join(", ", none.unreachableGoals()));
    }
    return sb.toString();
  }

  private static List<String> initFacts(Resolution r) {
    return r.problem().init().stream().filter(e -> e instanceof Atom).map(e -> key((Atom) e)).toList();
  }

  private static Optional<AddedFact> added(Resolution r, String wanted) {
    return r.addedFacts().stream().filter(f -> key(f.atom()).equals(wanted)).findFirst();
  }

  private static String addedSummary(Resolution r) {
    if (r.addedFacts().isEmpty()) {
      return "nothing";
    }
    return r.addedFacts().stream()
        .map(f -> ResolutionReport.factText(f.atom()) + " (" + ResolutionReport.origin(f.provenance()) + ")")
        .collect(Collectors.joining(", "));
  }

  private static String key(InitElement atom) {
    return normalized(ResolutionReport.factText((Atom) atom));
  }

  /** PDDL names are case-insensitive; spaces between tokens do not matter. */
  static String normalized(String fact) {
    String t = fact.trim().toLowerCase(Locale.ROOT).replace("(", " ( ").replace(")", " ) ").trim();
    return t.replaceAll("\\s+", " ").replace("( ", "(").replace(" )", ")");
  }
}
