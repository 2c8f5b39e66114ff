package org.pddls.maven;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.apache.maven.plugin.MojoFailureException;
import org.apache.maven.plugins.annotations.LifecyclePhase;
import org.apache.maven.plugins.annotations.Mojo;
import org.apache.maven.plugins.annotations.Parameter;
import org.pddls.core.plan.Plan;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.validate.PlanValidator;
import org.pddls.planner.validate.ValidationReport;
import org.pddls.resolver.Resolution;

/**
 * {@code pddls:plan}: each scenario resolved and planned with the embedded planner, every plan validated;
 * a scenario whose outcome differs from its {@code <expect>} (or whose plan is longer than {@code
 * <maxSteps>}) fails the build, naming the scenario and the outcome.
 */
@Mojo(name = "plan", defaultPhase = LifecyclePhase.VERIFY, threadSafe = true)
public class PlanMojo extends AbstractPddlsMojo {

  /** The planner's time limit per scenario, in seconds. */
  @Parameter(property = "pddls.planTimeout", defaultValue = "60")
  protected int planTimeout;

  @Override
  protected void run() throws MojoFailureException {
    Inputs inputs = new Inputs(basedir);
    EmbeddedPlanner planner =
        EmbeddedPlanner.create(PlannerSettings.builder().timeout(Duration.ofSeconds(planTimeout)).build());
    List<String> failures = new ArrayList<>();
    for (Scenario s : scenarios()) {
      String failure = check(s, inputs, planner);
      if (failure == null) {
        getLog().info("pddls plan: scenario " + s.name() + ": as expected (" + s.expect() + ")");
      } else {
        getLog().error("pddls plan: scenario " + s.name() + ": " + failure);
        failures.add("scenario " + s.name() + ": " + failure);
      }
    }
    if (!failures.isEmpty()) {
      throw new MojoFailureException(String.join("\n", failures));
    }
  }

  /** Null when the outcome is the expected one, else what came instead. */
  private String check(Scenario s, Inputs inputs, EmbeddedPlanner planner) {
    String expect = s.expect().toLowerCase(Locale.ROOT);
    if (!expect.equals("solvable") && !expect.equals("unsolvable")) {
      return "<expect> is '" + s.expect() + "': write solvable or unsolvable";
    }
    Resolution r;
    try {
      r = inputs.resolve(s, this::print);
    } catch (Inputs.Failed e) {
      e.diagnostics.forEach(this::print);
      return "expected " + expect + ", but the inputs have errors: " + e.getMessage();
    }
    PlanningResult result;
    try {
      result = planner.plan(r.domain(), r.problem());
    } catch (RuntimeException e) {
      return "expected " + expect + ", but the planner failed: " + e.getMessage();
    }
    if (result instanceof PlanningResult.NoPlan none) {
      String outcome = none.reason().name().toLowerCase(Locale.ROOT).replace('_', ' ') + ": " + none.explanation()
          + (none.unreachableGoals().isEmpty() ? "" : "; unreachable goal literals: "
              + String.join(", ", none.unreachableGoals()));
      boolean proved = none.reason() == PlanningResult.NoPlanReason.UNSOLVABLE;
      return expect.equals("unsolvable") && proved ? null : "expected " + expect + ", but " + outcome;
    }
    Plan plan = ((PlanningResult.Solved) result).plan();
    ValidationReport report = PlanValidator.create().validate(r.domain(), r.problem(), plan);
    if (!report.valid()) {
      return "the planner's plan is invalid: " + report.describe();
    }
    if (expect.equals("unsolvable")) {
      return "expected unsolvable, but solvable: a plan of " + plan.length() + " steps";
    }
    if (s.maxSteps() != null && plan.length() > s.maxSteps()) {
      return "expected a plan of at most " + s.maxSteps() + " steps, but the plan has " + plan.length();
    }
    getLog().info("pddls plan: scenario " + s.name() + ": a plan of " + plan.length() + " steps, valid");
    return null;
  }
}
