package org.pddls.examples.robotcell;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Collectors;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.plan.LinkedPlan;
import org.pddls.jena.plan.LinkedStep;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.Planner;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.resolver.CallContext;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;

/**
 * The cell's control loop: the resolver is built once over the common-sense knowledge (HermiT classifies it
 * once); each cycle resolves the scene's problem with the scene's RDF added for that call only, within a
 * budget, and plans it. One controller per thread (the resolver is not thread-safe).
 */
public final class CellController {

  /** What one cycle gave: the plan by skill and object IRIs, or why there is none. */
  public record Cycle(Scene scene, Resolution resolution, PlanningResult result) {

    public boolean solved() {
      return result instanceof PlanningResult.Solved;
    }

    /** Each step as {@code <skill IRI>(<object IRI>, ...)}. */
    public List<String> steps() {
      if (!(result instanceof PlanningResult.Solved solved)) {
        return List.of();
      }
      List<String> out = new ArrayList<>();
      for (LinkedStep s : LinkedPlan.of(solved.plan(), List.of(resolution.names())).steps()) {
        String args = s.argumentIris().stream().map(i -> "<" + i.orElse("?") + ">").collect(Collectors.joining(", "));
        out.add("<" + s.actionIri().orElse(s.step().action()) + ">(" + args + ")");
      }
      return out;
    }
  }

  private final Domain domain;
  private final Resolver resolver;
  private final Planner planner;
  private final Duration budget;
  private int cycles;

  /**
   * @param budget each cycle's time for resolving and for planning
   */
  public CellController(Path domainFile, List<Path> knowledge, Duration budget) {
    this.domain = PddlParser.create().parseDomain(domainFile, ErrorHandler.silent());
    this.resolver = Resolver.builder()
        .knowledge(KnowledgeBase.builder().addAll(knowledge).build(ErrorHandler.silent()))
        .build(ErrorHandler.silent());
    this.planner = EmbeddedPlanner.create(PlannerSettings.builder().timeout(budget).build());
    this.budget = budget;
  }

  /** The default cell: the project's domain and common-sense knowledge, a budget of 5 s per cycle. */
  public static CellController of(Path projectDir) {
    return new CellController(projectDir.resolve("src/main/pddls/domain.pddls"),
        List.of(projectDir.resolve("src/main/knowledge/commonsense.ttl")), Duration.ofSeconds(5));
  }

  /** Resolves and plans one scene. */
  public Cycle cycle(Scene scene) {
    int n = ++cycles;
    CallContext call = CallContext.builder()
        .scene("perception, cycle " + n, scene.turtle(), KnowledgeFormat.TURTLE)
        .timeout(budget)
        .build();
    Resolution r = resolver.resolve(List.of(domain),
        PddlParser.create().parseProblem(scene.problem(n), "cycle-" + n + ".pddls", ErrorHandler.silent()),
        call, ErrorHandler.silent());
    return new Cycle(scene, r, planner.plan(r.domain(), r.problem()));
  }
}
