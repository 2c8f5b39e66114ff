package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/** IBM's implementation's demo2 inputs, parsed and resolved unchanged. */
class PeerDemo2Test {

  private static final Path DEMO2 = Path.of(System.getProperty("pddls.corpus", "../shared/corpus"))
      .resolveSibling("peer").resolve("ibm-pddls-demo2");

  @Test
  void demo2NamesGetTheSeedsIris() {
    Path domainFile = DEMO2.resolve("demo2_domain.pddls");
    Path problemFile = DEMO2.resolve("demo2_problem.pddls");
    Assumptions.assumeTrue(
        Files.isReadable(domainFile) && Files.isReadable(problemFile), "IBM's demo2 files absent: " + DEMO2);
    List<Diagnostic> seen = new ArrayList<>();
    PddlParser parser = PddlParser.create();
    Domain domain = parser.parseDomain(domainFile, seen::add);
    Problem problem = parser.parseProblem(problemFile, seen::add);
    LinkedNames names = ContextResolver.create().resolve(problem, domain, seen::add);

    assertEquals(Optional.of("uri:cril/action/available"), names.iriOf(SymbolKind.PREDICATE, "available"));
    assertEquals(Optional.of("uri:cril/action/insertable"), names.iriOf(SymbolKind.PREDICATE, "insertable"));
    assertEquals(Optional.of("uri:cril/action/pick-n-insert"), names.iriOf(SymbolKind.ACTION, "pick-n-insert"));
    for (String o :
        List.of("CylindricalPillar_1", "TriangularPillar_2", "SquarePillar_3", "CylindricalHole_4",
            "TriangularHole_5", "SquareHole_6")) {
      assertEquals(Optional.of("uri:cril/demo2/" + o), names.iriOf(SymbolKind.OBJECT, o));
    }
    assertEquals(Optional.empty(), names.iriOf(SymbolKind.TYPE, "pillar"), "no mapping, no @vocab");
    assertEquals(
        Optional.empty(), names.iriOf(SymbolKind.FUNCTION, "number-of-pillars-inserted"));
    assertTrue(seen.isEmpty(), seen::toString);
  }
}
