package org.pddls.planner.validate;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.model.Problem;
import org.pddls.core.model.TypedName;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;

/**
 * Deliberately broken variants of a plan, each named for a test's display. The breaks are chosen
 * deterministically (mostly around the middle step), so that a run can be compared with the last one.
 */
final class PlanVariants {
  /**
   * The name of the variant that gives a step one argument too many. VAL ignores extra arguments and
   * accepts such a plan; we reject it (WRONG_ARITY), as the plan names no action of the domain.
   */
  static final String EXTRA_ARGUMENT = "an extra argument";

  private PlanVariants() {}

  static Map<String, Plan> of(Plan plan, Problem problem) {
    List<PlanStep> steps = plan.steps();
    Map<String, Plan> variants = new LinkedHashMap<>();
    variants.put("unknown action", Plan.of(insert(steps, 0, PlanStep.of("pddls-no-such-action"))));
    if (steps.isEmpty()) {
      return variants;
    }
    int middle = steps.size() / 2;
    variants.put("drop step " + (middle + 1), Plan.of(remove(steps, middle)));
    for (int i = middle; i + 1 < steps.size(); i++) {
      if (!steps.get(i).equals(steps.get(i + 1))) {
        List<PlanStep> swapped = new ArrayList<>(steps);
        swapped.set(i, steps.get(i + 1));
        swapped.set(i + 1, steps.get(i));
        variants.put("swap steps " + (i + 1) + " and " + (i + 2), Plan.of(swapped));
        break;
      }
    }
    for (int i = middle; i < steps.size(); i++) {
      PlanStep step = steps.get(i);
      if (!step.arguments().isEmpty() && !problem.objects().isEmpty()) {
        String other = otherObject(problem, step.arguments().get(0));
        List<String> arguments = new ArrayList<>(step.arguments());
        arguments.set(0, other);
        List<PlanStep> replaced = new ArrayList<>(steps);
        replaced.set(i, new PlanStep(step.action(), arguments));
        variants.put("step " + (i + 1) + " argument 1 replaced by " + other, Plan.of(replaced));
        List<PlanStep> shorter = new ArrayList<>(steps);
        shorter.set(i, new PlanStep(step.action(), step.arguments().subList(0, step.arguments().size() - 1)));
        variants.put("step " + (i + 1) + " missing its last argument", Plan.of(shorter));
        List<String> longer = new ArrayList<>(step.arguments());
        longer.add(step.arguments().get(0));
        List<PlanStep> arity = new ArrayList<>(steps);
        arity.set(i, new PlanStep(step.action(), longer));
        variants.put(EXTRA_ARGUMENT + " at step " + (i + 1), Plan.of(arity));
        break;
      }
    }
    variants.put("first step appended", Plan.of(insert(steps, steps.size(), steps.get(0))));
    variants.put("last step dropped", Plan.of(remove(steps, steps.size() - 1)));
    return variants;
  }

  private static String otherObject(Problem problem, String current) {
    List<TypedName> objects = problem.objects();
    for (int i = 0; i < objects.size(); i++) {
      if (objects.get(i).name().equalsIgnoreCase(current)) {
        return objects.get((i + 1) % objects.size()).name();
      }
    }
    return objects.get(0).name();
  }

  private static List<PlanStep> insert(List<PlanStep> steps, int at, PlanStep step) {
    List<PlanStep> copy = new ArrayList<>(steps);
    copy.add(at, step);
    return copy;
  }

  private static List<PlanStep> remove(List<PlanStep> steps, int at) {
    List<PlanStep> copy = new ArrayList<>(steps);
    copy.remove(at);
    return copy;
  }
}
