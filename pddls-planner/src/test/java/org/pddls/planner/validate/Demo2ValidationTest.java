package org.pddls.planner.validate;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.PddlParser;

/**
 * IBM's demo2 (PDDLS with {@code :context}; {@code increase} and a numeric goal) as a numeric case:
 * as given it has no {@code insertable} facts (the resolver adds them); with the five the comments list,
 * SquarePillar_3 fits only CylindricalHole_4, which CylindricalPillar_1 needs too, so at most two pillars
 * go in and the goal (three) is unmet; asked for two, the plan is valid.
 */
class Demo2ValidationTest {
  private static final Path DEMO2 = Path.of(System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2"));
  private static Domain domain;
  private static Problem asGiven;
  private static Problem resolved;
  private static Problem twoPillars;

  @BeforeAll
  static void parse() {
    Path domainFile = DEMO2.resolve("demo2_domain.pddls");
    assumeTrue(Files.isRegularFile(domainFile), "IBM's demo2 is absent (" + DEMO2 + ")");
    PddlParser parser = PddlParser.create();
    DiagnosticCollector diagnostics = new DiagnosticCollector(ErrorHandler.silent());
    domain = parser.parseDomain(domainFile, diagnostics);
    asGiven = parser.parseProblem(DEMO2.resolve("demo2_problem.pddls"), diagnostics);
    diagnostics.throwIfErrors();
    Problem.Builder builder = asGiven.toBuilder();
    for (String fit : List.of("CylindricalPillar_1 CylindricalHole_4", "SquarePillar_3 SquareHole_6",
        "TriangularPillar_2 TriangularHole_5", "TriangularPillar_2 CylindricalHole_4",
        "SquarePillar_3 CylindricalHole_4")) {
      builder.init(Atom.of("insertable", fit.split(" ")));
    }
    resolved = builder.build();
    // The paper's point: SquarePillar_3 does not fit SquareHole_6; without that fact, ask for two pillars.
    twoPillars = resolved.toBuilder().init(resolved.init().stream()
        .filter(e -> !e.equals(Atom.of("insertable", "SquarePillar_3", "SquareHole_6")))
        .map(Demo2ValidationTest::askForTwo).toList()).build();
  }

  private static InitElement askForTwo(InitElement element) {
    if (element instanceof FluentAssignment assignment
        && assignment.function().function().equals("number-of-pillars-to-insert")) {
      return new FluentAssignment(new FunctionTerm("number-of-pillars-to-insert", List.of(), SourceSpan.NONE),
          NumberLiteral.of("2"), SourceSpan.NONE);
    }
    return element;
  }

  static Stream<Arguments> cases() {
    String insertC1 = "(pick-n-insert CylindricalPillar_1 CylindricalHole_4)";
    String insertT2 = "(pick-n-insert TriangularPillar_2 TriangularHole_5)";
    return Stream.of(
        Arguments.of("as given", "", "the plan ends without reaching the goal: (= (number-of-pillars-inserted) "
            + "(number-of-pillars-to-insert)) is false ((number-of-pillars-inserted) = 0, (number-of-pillars-to-insert) = 3)"),
        Arguments.of("as given", insertC1, "step 1 " + insertC1
            + ": precondition not satisfied: (insertable CylindricalPillar_1 CylindricalHole_4) is false"),
        Arguments.of("resolved", insertC1 + " " + insertT2 + " (pick-n-insert SquarePillar_3 SquareHole_6)",
            "plan valid (3 steps, cost 3)"),
        Arguments.of("two pillars", insertC1 + " " + insertT2 + " (pick-n-insert SquarePillar_3 SquareHole_6)",
            "step 3 (pick-n-insert SquarePillar_3 SquareHole_6): precondition not satisfied: "
                + "(insertable SquarePillar_3 SquareHole_6) is false"),
        Arguments.of("two pillars", insertC1 + " " + insertT2, "plan valid (2 steps, cost 2)"),
        Arguments.of("two pillars", "(pick-n-insert squarepillar_3 cylindricalhole_4) " + insertT2,
            "plan valid (2 steps, cost 2)"),
        Arguments.of("two pillars", insertC1 + " (pick-n-insert SquarePillar_3 CylindricalHole_4)",
            "step 2 (pick-n-insert SquarePillar_3 CylindricalHole_4): precondition not satisfied: "
                + "(clear CylindricalHole_4) is false"));
  }

  @ParameterizedTest(name = "{0}: {1}")
  @MethodSource("cases")
  void validates(String variant, String plan, String expected) {
    Problem problem = switch (variant) {
      case "as given" -> asGiven;
      case "resolved" -> resolved;
      default -> twoPillars;
    };
    assertEquals(expected, PlanValidator.create().validate(domain, problem, InlineTask.plan(plan)).describe());
  }
}
