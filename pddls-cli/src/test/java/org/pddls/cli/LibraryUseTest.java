package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.plan.PlanText;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.PlanningResult;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;

/** The README's library example, as written there: parse, check, resolve once per scene, plan. */
class LibraryUseTest {

  @Test
  void theReadmeExamplePlansThePapersPegsAndHoles() {
    List<Diagnostic> reported = new ArrayList<>();
    ErrorHandler print = reported::add;
    PddlParser parser = PddlParser.create();
    Domain domain = parser.parseDomain(Fixtures.scenario("pegs-and-holes", "domain.pddls"), print);
    Problem problem = parser.parseProblem(Fixtures.scenario("pegs-and-holes", "problem.pddls"), print);
    ModelChecker.create(CheckSettings.LENIENT).check(problem, domain, print);

    KnowledgeBase kb = KnowledgeBase.builder()
        .add(Path.of(Fixtures.ontology("pegs-and-holes.ttl")))
        .add(Path.of(Fixtures.ontology("pegs-and-holes-objects.ttl")))
        .build(print);
    Resolver resolver = Resolver.builder().knowledge(kb).build(print);
    Resolution resolution = resolver.resolve(List.of(domain), problem, print);

    PlanningResult result = EmbeddedPlanner.create().plan(resolution.domain(), resolution.problem());
    PlanningResult.Solved solved = assertInstanceOf(PlanningResult.Solved.class, result);
    String text = PlanText.write(solved.plan()).toLowerCase(Locale.ROOT);
    assertTrue(text.startsWith("(pick-n-insert cylindricalpillar_1 cylindricalhole_4)"), text);
    assertEquals(1, solved.plan().steps().size());
    assertTrue(reported.stream().noneMatch(d -> d.severity() == Severity.ERROR), reported.toString());
  }
}
