package org.pddls.junit;

import java.util.ArrayList;
import java.util.List;
import org.opentest4j.AssertionFailedError;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.PlannerSettings;
import org.pddls.planner.PlanningResult;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;

/** Reads, resolves and plans one scenario, turning bad input into an assertion failure that names it. */
final class ScenarioRun {

  private ScenarioRun() {}

  static Resolution resolve(Scenario s) {
    try {
      List<Domain> domains = new ArrayList<>();
      PddlParser parser = PddlParser.create();
      for (Scenario.Source d : s.domains()) {
        domains.add(d.file() != null ? parser.parseDomain(d.file(), ErrorHandler.silent())
            : parser.parseDomain(d.text(), d.name(), ErrorHandler.silent()));
      }
      Scenario.Source p = s.problem();
      Problem problem = p.file() != null ? parser.parseProblem(p.file(), ErrorHandler.silent())
          : parser.parseProblem(p.text(), p.name(), ErrorHandler.silent());
      ScenarioResolvers resolvers = ScenarioResolvers.current();
      if (resolvers == null) {
        return ScenarioResolvers.build(s.knowledge()).resolve(domains, problem, ErrorHandler.silent());
      }
      Resolver resolver = resolvers.resolverFor(s.knowledge());
      synchronized (resolver) {
        return resolver.resolve(domains, problem, ErrorHandler.silent());
      }
    } catch (InputException e) {
      throw new AssertionFailedError("scenario " + s.name() + " could not be resolved:\n" + e.getMessage(), e);
    }
  }

  static PlanningResult plan(Scenario s, Resolution r) {
    try {
      return EmbeddedPlanner.create(PlannerSettings.builder().timeout(s.planTimeout()).build())
          .plan(r.domain(), r.problem());
    } catch (InputException e) {
      throw new AssertionFailedError("scenario " + s.name() + " could not be planned:\n" + e.getMessage(), e);
    } catch (RuntimeException e) {
      throw new AssertionFailedError("scenario " + s.name() + ": the planner failed: " + e.getMessage(), e);
    }
  }
}
