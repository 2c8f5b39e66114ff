package org.pddls.planner;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.planner.internal.Deadline;
import org.pddls.planner.internal.ground.Grounder;
import org.pddls.planner.internal.ground.Grounding;
import org.pddls.planner.internal.search.Search;
import org.pddls.planner.internal.search.SearchResult;
import org.pddls.planner.internal.task.GroundAction;
import org.pddls.planner.internal.task.GroundTask;
import org.pddls.planner.validate.PlanValidator;
import org.pddls.planner.validate.ValidationReport;

/**
 * The planner that needs nothing installed: grounds the problem (ADL normalized, relaxed reachability),
 * searches (lama-first's search with h_FF and landmark counts by default, see {@link PlannerSettings}), and validates every
 * plan it found against the lifted domain with {@link PlanValidator} before returning it — so a plan it
 * returns is valid, or it throws.
 *
 * <p>Thread-safe and stateless between calls: one instance can serve many requests.
 */
public final class EmbeddedPlanner implements Planner {

  private final PlannerSettings settings;
  private final PlanValidator validator = PlanValidator.create();

  private EmbeddedPlanner(PlannerSettings settings) {
    this.settings = Objects.requireNonNull(settings, "settings");
  }

  public static EmbeddedPlanner create() {
    return new EmbeddedPlanner(PlannerSettings.DEFAULT);
  }

  public static EmbeddedPlanner create(PlannerSettings settings) {
    return new EmbeddedPlanner(settings);
  }

  public PlannerSettings settings() {
    return settings;
  }

  @Override
  public String name() {
    return "embedded";
  }

  /**
   * @throws UnsupportedFeatureException for durative actions, preferences and the like, which the
   *     embedded planner does not plan (give them to an external planner), and for derived predicates
   *     that are not stratified, which no planner does
   * @throws PlanningCancelledException when the settings' cancellation signal said true
   */
  @Override
  public PlanningResult plan(Domain domain, Problem problem) {
    long start = System.nanoTime();
    // One limit for the whole call: grounding a large task can take longer than its search.
    Deadline deadline = Deadline.after(settings.timeout(), settings.cancelled());
    Grounding grounding;
    try {
      grounding = Grounder.ground(domain, problem, deadline);
    } catch (Deadline.Exceeded e) {
      stopIfCancelled(deadline, "grounding");
      return groundingStopped(PlanningResult.NoPlanReason.TIME_LIMIT,
          "the time limit of " + seconds(settings.timeout()) + " passed while grounding the task", start);
    } catch (OutOfMemoryError e) {
      return groundingStopped(PlanningResult.NoPlanReason.MEMORY_LIMIT,
          "the JVM ran out of memory while grounding the task", start);
    }
    GroundTask task = grounding.task();
    Duration grounded = Duration.ofNanos(System.nanoTime() - start);
    if (!grounding.unreachableGoals().isEmpty()) {
      return new PlanningResult.NoPlan(PlanningResult.NoPlanReason.UNSOLVABLE,
          "no sequence of actions reaches the goal: " + String.join(", ", grounding.unreachableGoals())
              + (grounding.unreachableGoals().size() == 1 ? " is" : " are")
              + " not reachable even ignoring deletes and numeric conditions",
          grounding.unreachableGoals(), statistics(grounded, Duration.ZERO, task, 0, 0, 0));
    }
    long searchStart = System.nanoTime();
    SearchResult result = Search.run(task, settings, deadline,
        better -> settings.betterPlans().accept(validated(domain, problem, planOf(task, better))));
    Duration searched = Duration.ofNanos(System.nanoTime() - searchStart);
    if (result instanceof SearchResult.Failed) {
      stopIfCancelled(deadline, "the search");
    }
    if (result instanceof SearchResult.Failed failed) {
      String explanation = failed.reason() == PlanningResult.NoPlanReason.UNSOLVABLE
          ? failed.explanation() + idleObjects(problem, task)
          : failed.explanation();
      return new PlanningResult.NoPlan(failed.reason(), explanation, List.of(),
          statistics(grounded, searched, task, failed.expanded(), failed.evaluated(), failed.generated()));
    }
    SearchResult.Found found = (SearchResult.Found) result;
    Plan plan = validated(domain, problem, planOf(task, found));
    return new PlanningResult.Solved(plan,
        statistics(grounded, searched, task, found.expanded(), found.evaluated(), found.generated()));
  }

  /** A cancelled call ends here: its limits were reached because it was cancelled, not by the task. */
  private static void stopIfCancelled(Deadline deadline, String stage) {
    if (deadline.cancelled()) {
      throw new PlanningCancelledException("the planning call was cancelled during " + stage);
    }
  }

  /** The plan with its validated cost; a plan that does not validate is a bug of ours, never handed out. */
  private Plan validated(Domain domain, Problem problem, Plan plan) {
    ValidationReport report = validator.validate(domain, problem, plan);
    if (!report.valid()) {
      // A bug of ours, never the user's input: refuse to hand an invalid plan to a robot.
      throw new PlanningException("internal error: the plan found does not validate (" + report.describe()
          + "); please report this with the domain and problem");
    }
    return plan.withCost(report.cost());
  }

  /**
   * Objects no reachable action takes as an argument: when a goal is out of reach, these are usually why
   * (IBM's demo2: no hole fits SquarePillar_3, so it can never be inserted).
   */
  private static String idleObjects(Problem problem, GroundTask task) {
    java.util.Set<String> used = new java.util.TreeSet<>(String.CASE_INSENSITIVE_ORDER);
    for (GroundAction action : task.actions()) {
      if (!action.auxiliary()) {
        used.addAll(action.arguments());
      }
    }
    List<String> idle = new ArrayList<>();
    for (var object : problem.objects()) {
      if (!used.contains(object.name())) {
        idle.add(object.name());
      }
    }
    return idle.isEmpty() || task.actions().isEmpty() ? ""
        : "; no reachable action involves " + String.join(", ", idle);
  }

  private static Plan planOf(GroundTask task, SearchResult.Found found) {
    List<PlanStep> steps = new ArrayList<>();
    for (int index : found.actions()) {
      GroundAction action = task.actions().get(index);
      if (!action.auxiliary()) {
        steps.add(new PlanStep(action.name(), action.arguments()));
      }
    }
    return Plan.of(steps);
  }

  private static PlanningResult groundingStopped(PlanningResult.NoPlanReason reason, String explanation, long start) {
    return new PlanningResult.NoPlan(reason, explanation, List.of(), new PlanningStatistics(
        Duration.ofNanos(System.nanoTime() - start), Duration.ZERO, -1, -1, 0, 0, 0));
  }

  /** "3 s", "2.5 s". */
  private static String seconds(Duration d) {
    return org.pddls.core.plan.PlanText.formatNumber(d.toMillis() / 1000.0) + " s";
  }

  private static PlanningStatistics statistics(Duration grounding, Duration search, GroundTask task,
      long expanded, long evaluated, long generated) {
    return new PlanningStatistics(grounding, search, task.facts().size(), task.actions().size(),
        expanded, evaluated, generated);
  }
}
