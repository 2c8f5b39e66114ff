package org.pddls.planner.internal.search;

import java.io.IOException;
import java.nio.file.Path;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.planner.internal.Deadline;
import org.pddls.planner.internal.ground.Grounder;
import org.pddls.planner.internal.ground.Grounding;

/** Our heuristic values at the initial state of a task, action costs counted as one (lama-first's). */
record OurInitialValues(double add, double max, double ff, double landmarkCount, int landmarks) {

  static OurInitialValues of(Path domainFile, Path problemFile) throws IOException {
    PddlParser parser = PddlParser.create();
    Domain domain = parser.parseDomain(domainFile, new DiagnosticCollector(ErrorHandler.silent()));
    Problem problem = parser.parseProblem(problemFile, new DiagnosticCollector(ErrorHandler.silent()));
    Grounding grounding = Grounder.ground(domain, problem);
    CompiledTask task = new CompiledTask(grounding.task());
    RelaxedTask relaxed = new RelaxedTask(task);
    long[] initial = task.initialWords;
    double[] values = task.initialValues;
    double add = new AdditiveHeuristic(relaxed, CostType.ONE).evaluate(initial, values);
    double max = new MaxHeuristic(relaxed, CostType.ONE).evaluate(initial, values);
    double ff = new FfHeuristic(relaxed, CostType.ONE).evaluate(initial, values);
    LandmarkGraph graph = LandmarkGraph.build(relaxed, initial, Deadline.after(java.time.Duration.ofMinutes(1)));
    double lm = new LandmarkCountHeuristic(relaxed, graph).evaluate(initial, null);
    return new OurInitialValues(add, max, ff, lm, graph.size());
  }
}
