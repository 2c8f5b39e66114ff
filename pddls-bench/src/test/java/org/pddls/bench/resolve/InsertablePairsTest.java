package org.pddls.bench.resolve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.bench.generate.PegsAndHolesGenerator;

/**
 * The benchmark's independent expectation: the rule evaluated by hand over the written N-Triples agrees with
 * the generator's own count (so the two could only be wrong together by the same amount), and reads the
 * rule's meaning on a hand-made example.
 */
class InsertablePairsTest {

  @TempDir Path dir;

  @ParameterizedTest(name = "N = {0}, seed {1}")
  @CsvSource({"1, 1", "30, 42", "200, 7"})
  void agreesWithTheGeneratorsCount(int n, long seed) throws Exception {
    Path domain = Files.writeString(dir.resolve("domain.pddls"), "(define (domain d))");
    ResolveCase c = ScaledPegsAndHoles.write(n, seed, domain, dir);
    assertEquals(new PegsAndHolesGenerator(n, seed).expectedInsertable(), c.expected().size());
  }

  @Test
  void theScaledProblemTypesPillarsAsPillarsAndHolesAsHoles() throws Exception {
    Path domain = Files.writeString(dir.resolve("domain.pddls"), "(define (domain d))");
    String problem = Files.readString(ScaledPegsAndHoles.write(5, 42, domain, dir).problem());
    assertEquals(5, problem.lines().filter(l -> l.matches("\\s*Pillar_\\d+ - pillar")).count(), problem);
    assertEquals(5, problem.lines().filter(l -> l.matches("\\s*Hole_\\d+ - hole\\)?")).count(), problem);
  }

  @Test
  void sameShapeAndNoLargerPillarOnly() throws Exception {
    String s = "<uri:cril/shapes#";
    Path kb = Files.writeString(dir.resolve("kb.nt"), String.join("\n",
        s + "Pillar> <http://www.w3.org/2000/01/rdf-schema#subClassOf> <http://www.w3.org/2002/07/owl#Thing> .",
        s + "RoundPeg> <http://www.w3.org/2000/01/rdf-schema#subClassOf> " + s + "Pillar> .",
        s + "RoundHole> <http://www.w3.org/2000/01/rdf-schema#subClassOf> " + s + "Hole> .",
        s + "SquareHole> <http://www.w3.org/2000/01/rdf-schema#subClassOf> " + s + "Hole> .",
        s + "RoundPeg> " + s + "sectionShape> " + s + "Circle> .",
        s + "RoundHole> " + s + "sectionShape> " + s + "Circle> .",
        s + "SquareHole> " + s + "sectionShape> " + s + "Square> .",
        "<x:p> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> " + s + "RoundPeg> .",
        "<x:p> " + s + "size> \"5.0\"^^<http://www.w3.org/2001/XMLSchema#decimal> .",
        "<x:big> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> " + s + "RoundHole> .",
        "<x:big> " + s + "size> \"5\"^^<http://www.w3.org/2001/XMLSchema#decimal> .",
        "<x:small> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> " + s + "RoundHole> .",
        "<x:small> " + s + "size> \"4.5\"^^<http://www.w3.org/2001/XMLSchema#decimal> .",
        "<x:square> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> " + s + "SquareHole> .",
        "<x:square> " + s + "size> \"9.0\"^^<http://www.w3.org/2001/XMLSchema#decimal> .",
        "_:b0 <uri:other> \"ignored\" ."));
    assertEquals(Set.of(List.of("x:p", "x:big")), InsertablePairs.of(kb));
  }

  @Test
  void aLineThatIsNotNTriplesFailsTheRun() throws Exception {
    Path kb = Files.writeString(dir.resolve("kb.ttl"), "@prefix s: <uri:cril/shapes#> .\n");
    assertThrows(IllegalArgumentException.class, () -> InsertablePairs.of(kb));
  }
}
