package org.pddls.planner.external.internal;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Problem;
import org.pddls.core.model.TypedName;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.core.plan.PlanSyntaxException;
import org.pddls.core.plan.PlanText;
import org.pddls.planner.PlanningException;

/**
 * Reads the plan an external planner wrote and gives its names back the domain's spelling: Fast
 * Downward lower-cases every name, and the IRIs of a PDDLS plan are looked up by the names as written.
 */
public final class PlanReader {

  /** A step line, as planners print it on stdout among other output: {@code [N:] (name args) [[d]]}. */
  private static final Pattern STEP_LINE =
      Pattern.compile("^\\s*(?:[-+]?[0-9.]+\\s*:\\s*)?\\(\\s*[A-Za-z_][^()]*\\)\\s*(?:\\[[^\\]]*\\])?\\s*(?:;.*)?$");
  private static final Pattern COST_LINE = Pattern.compile("^\\s*;+\\s*cost\\s*=.*$");

  private final Map<String, String> actions = new HashMap<>();
  private final Map<String, String> objects = new HashMap<>();

  public PlanReader(Domain domain, Problem problem) {
    domain.actions().forEach(action -> actions.put(PddlNames.key(action.name()), action.name()));
    for (List<TypedName> names : List.of(domain.constants(), problem.objects())) {
      names.forEach(object -> objects.put(PddlNames.key(object.name()), object.name()));
    }
  }

  /** Parses a plan file. */
  public Plan readFile(Path file, String planner) {
    return parse(OutputTail.read(file), file.getFileName().toString(), planner);
  }

  /** Parses plan text; {@code source} names it in errors. */
  public Plan parse(String text, String source, String planner) {
    try {
      return restore(PlanText.parse(text, source));
    } catch (PlanSyntaxException e) {
      throw new PlanningException(planner + " wrote a plan that cannot be read: " + e.getMessage(), e);
    }
  }

  /**
   * Keeps only the lines of {@code output} that are plan steps or a cost comment, for planners that print
   * their plan among other output.
   */
  public static String stepLines(String output) {
    StringBuilder plan = new StringBuilder();
    for (String line : output.split("\\R")) {
      if (STEP_LINE.matcher(line).matches() || COST_LINE.matcher(line).matches()) {
        plan.append(line).append('\n');
      }
    }
    return plan.toString();
  }

  private Plan restore(Plan plan) {
    List<PlanStep> steps = plan.steps().stream()
        .map(step -> new PlanStep(actions.getOrDefault(PddlNames.key(step.action()), step.action()),
            step.arguments().stream().map(argument -> objects.getOrDefault(PddlNames.key(argument), argument)).toList()))
        .toList();
    return new Plan(steps, plan.cost());
  }

}
