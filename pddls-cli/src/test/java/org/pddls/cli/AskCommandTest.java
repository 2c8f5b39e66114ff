package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {@code pddls ask}: the three answers with their reasons, and bad input ending in exit 2. */
class AskCommandTest {


  /** A small ontology of its own: disjoint classes and a negative property assertion. */
  private static final String ANIMALS = """
      @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      :Cat a owl:Class ; owl:disjointWith :Dog . :Dog a owl:Class .
      :likes a owl:ObjectProperty .
      :tom a owl:NamedIndividual , :Cat . :rex a owl:NamedIndividual .
      [] a owl:NegativePropertyAssertion ; owl:sourceIndividual :tom ;
         owl:assertionProperty :likes ; owl:targetIndividual :rex .
      """;

  private static final String ANIMALS_DOMAIN = """
      (define (domain animals) (:requirements :strips :semantics)
        (:context ex - urn:ex: cat - ex:Cat dog - ex:Dog likes - ex:likes tom - ex:tom rex - ex:rex)
        (:constants tom rex)
        (:predicates (cat ?x) (dog ?x) (likes ?x ?y)))
      """;

  @TempDir Path dir;

  private static String stacking(String file) {
    return Fixtures.path("stacking", file);
  }

  private static String stackingOntology() {
    return Fixtures.root().resolve("../../../ontologies/examples/stacking.ttl").normalize().toString();
  }

  private static CliRun askStacking(String... literals) {
    List<String> args = new java.util.ArrayList<>(List.of("ask", "--kb", stackingOntology(),
        "--domain", stacking("domain.pddls"), "--problem", stacking("problem.pddls")));
    args.addAll(List.of(literals));
    return CliRun.run(args.toArray(String[]::new));
  }

  @Test
  void stackingKnowledgeForbidsTheBookOnThePyramidOnly() {
    CliRun r = askStacking("(cannot-be-on-top-of book pyramid)", "(cannot-be-on-top-of book box)",
        "(on-table book)");
    assertEquals(0, r.exitCode(), r::toString);
    List<String> lines = r.out().lines().toList();
    assertEquals(3, lines.size(), r::toString);
    assertEquals("entailed (cannot-be-on-top-of book pyramid): inferred by OWL (HermiT)", lines.get(0));
    assertTrue(lines.get(1).startsWith("not-entailed (cannot-be-on-top-of book box): "), r::toString);
    assertEquals("entailed (on-table book): asserted in " + stacking("problem.pddls"), lines.get(2));
  }

  /** The rule needs facts OWL infers about individuals nobody asked about (the section shapes). */
  @Test
  void paperPegsAndHolesEstablishesInsertableOverOwlInferences() {
    String examples = Fixtures.root().resolve("../../../ontologies/examples/").normalize().toString();
    CliRun r = CliRun.run("ask",
        "--kb", examples + "/pegs-and-holes.ttl", "--kb", examples + "/pegs-and-holes-objects.ttl",
        "--domain", Fixtures.path("pegs-and-holes", "domain.pddls"),
        "--problem", Fixtures.path("pegs-and-holes", "problem.pddls"),
        "(insertable CylindricalPillar_1 CylindricalHole_4)", "(insertable TriangularPillar_2 CylindricalHole_4)");
    assertEquals(0, r.exitCode(), r::toString);
    List<String> lines = r.out().lines().toList();
    assertTrue(lines.get(0).startsWith("entailed (insertable CylindricalPillar_1 CylindricalHole_4):"
        + " established by rule uri:cril/action/insertable"), r::toString);
    assertTrue(lines.get(1).startsWith("not-entailed (insertable TriangularPillar_2 CylindricalHole_4)"), r::toString);
  }

  @Test
  void peerDemo2EstablishesInsertableByItsSparqlRule() {
    Assumptions.assumeTrue(Files.isDirectory(Fixtures.PEER), "IBM's demo2 not found at " + Fixtures.PEER);
    CliRun r = CliRun.run("ask", "--kb", Fixtures.PEER.resolve("hole_onto.ttl").toString(),
        "--kb", Fixtures.PEER.resolve("objects.ttl").toString(),
        "--domain", Fixtures.PEER.resolve("demo2_domain.pddls").toString(),
        "--problem", Fixtures.PEER.resolve("demo2_problem.pddls").toString(),
        "(insertable CylindricalPillar_1 CylindricalHole_4)", "(insertable SquarePillar_3 SquareHole_6)");
    assertEquals(0, r.exitCode(), r::toString);
    List<String> lines = r.out().lines().toList();
    assertTrue(lines.get(0).startsWith("entailed (insertable CylindricalPillar_1 CylindricalHole_4):"
        + " established by rule uri:cril/action/insertable sparql"), r::toString);
    assertTrue(lines.get(1).startsWith("not-entailed (insertable SquarePillar_3 SquareHole_6)"), r::toString);
    assertTrue(r.err().contains("InsertableConstraint"), () -> "the misspelt shape is a warning\n" + r);
  }

  @Test
  void negationsEntailedByDisjointnessAndNegativeAssertionsAreContradicted() throws IOException {
    Path kb = write("animals.ttl", ANIMALS);
    Path domain = write("animals.pddls", ANIMALS_DOMAIN);
    CliRun r = CliRun.run("ask", "--kb", kb.toString(), "--domain", domain.toString(),
        "(dog tom)", "(likes tom rex)", "(cat tom)", "(dog rex)", "(not (dog tom))");
    assertEquals(0, r.exitCode(), r::toString);
    List<String> words = r.out().lines().map(l -> l.split(" ")[0]).toList();
    assertEquals(List.of("contradicted", "contradicted", "entailed", "not-entailed", "entailed"), words, r::toString);
    assertTrue(r.out().contains("(cat tom): asserted in " + kb), r::toString);
  }

  @Test
  void inconsistentKnowledgeExitsTwoWithTheAxioms() throws IOException {
    Path kb = write("inconsistent.ttl", ANIMALS + ":tom a :Dog .\n");
    Path domain = write("animals.pddls", ANIMALS_DOMAIN);
    CliRun r = CliRun.run("ask", "--kb", kb.toString(), "--domain", domain.toString(), "(cat tom)");
    assertEquals(2, r.exitCode(), r::toString);
    assertEquals("", r.out(), r::toString);
    assertTrue(r.err().contains("Dog") && r.err().contains("Cat"), () -> "the justification names the axioms\n" + r);
    assertTrue(!r.err().contains("\tat "), r::toString);
  }

  /** A literal outside its datatype's lexical space is a contradiction in OWL: exit 2, not an internal error. */
  @Test
  void anIllTypedLiteralIsInconsistentKnowledge() throws IOException {
    Path kb = write("ill-typed.ttl", ANIMALS + "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
        + "<urn:ex:age> a <http://www.w3.org/2002/07/owl#DatatypeProperty> .\n"
        + "<urn:ex:tom> <urn:ex:age> \"three\"^^xsd:integer .\n");
    Path domain = write("animals.pddls", ANIMALS_DOMAIN);
    CliRun r = CliRun.run("ask", "--kb", kb.toString(), "--domain", domain.toString(), "(cat tom)");
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("[ill-typed-literal]") && r.err().contains("\"three\""), r::toString);
    assertTrue(r.err().contains(kb + ":9:"), () -> "the reader's warning says where\n" + r);
    assertTrue(!r.err().contains("internal error") && !r.err().contains("\tat "), r::toString);
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource(
      delimiterString = "|",
      textBlock =
          """
          unknown object      | (cannot-be-on-top-of book table)       | unknown-name
          unknown predicate   | (above book box)                       | unknown-name
          wrong arity         | (cannot-be-on-top-of book)             | arity
          not ground          | (cannot-be-on-top-of ?x box)           | not-ground
          bad syntax          | (cannot-be-on-top-of book box          | LITERAL 1
          not a literal       | (and (on book box) (on box book))      | not-a-literal
          """)
  void badLiteralsExitTwo(String what, String literal, String expected) {
    CliRun r = askStacking(literal);
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(expected), () -> what + "\n" + r);
    assertEquals("", r.out(), r::toString);
  }

  @Test
  void aNameWithoutAnIriExitsTwo() throws IOException {
    Path kb = write("animals.ttl", ANIMALS);
    Path domain = write("animals.pddls", ANIMALS_DOMAIN.replace(" rex - ex:rex", ""));
    CliRun r = CliRun.run("ask", "--kb", kb.toString(), "--domain", domain.toString(), "(dog rex)");
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("no-iri"), r::toString);
  }

  @Test
  void aReasoningTimeoutExitsTwoWithAClearMessage() throws IOException {
    Path kb = write("hard.ttl", hardTBox(300));
    Path domain = write("animals.pddls", ANIMALS_DOMAIN);
    long start = System.nanoTime();
    CliRun r = CliRun.run("ask", "--kb", kb.toString(), "--domain", domain.toString(), "--timeout", "1",
        "(cat tom)");
    long seconds = (System.nanoTime() - start) / 1_000_000_000L;
    assertEquals(2, r.exitCode(), r::toString);
    assertEquals("", r.out(), r::toString);
    assertTrue(r.err().contains("reasoning-timeout") && r.err().contains("did not finish within 1000 ms")
        && r.err().contains("raise --timeout (now 1 s)"), r::toString);
    assertTrue(!r.err().contains("\tat "), r::toString);
    assertTrue(seconds < 30, () -> "the watchdog stops HermiT: " + seconds + " s\n" + r);
  }

  /** A rule's error and an inconsistency are placed at the knowledge file, with a hint naming the option. */
  @Test
  void ruleAndInconsistencyErrorsNameTheKnowledgeFile() throws IOException {
    Path domain = write("animals.pddls", ANIMALS_DOMAIN);
    Path rules = write("rules.ttl", ANIMALS + "<urn:ex:likes> <uri:pddls#establishedWith> \"SELECT ?x WHERE {\"@sparql .\n");
    CliRun bad = CliRun.run("ask", "--kb", rules.toString(), "--domain", domain.toString(), "(cat tom)");
    assertEquals(2, bad.exitCode(), bad::toString);
    assertTrue(placed(bad.err(), rules, "error: SPARQL rule #1 of <urn:ex:likes>"), bad::toString);
    assertTrue(!bad.err().contains("<input>"), bad::toString);

    Path missing = write("missing.ttl", ANIMALS + "<urn:ex:likes> <uri:pddls#establishedWith> <urn:ex:NoShape> .\n");
    CliRun warned = CliRun.run("ask", "--kb", missing.toString(), "--domain", domain.toString(), "(cat tom)");
    assertEquals(0, warned.exitCode(), warned::toString);
    assertTrue(placed(warned.err(), missing, "warning: rule of <urn:ex:likes> names shape"), warned::toString);

    Path inconsistent = write("inconsistent.ttl", ANIMALS + "<urn:ex:tom> a <urn:ex:Dog> .\n");
    CliRun r = CliRun.run("ask", "--kb", inconsistent.toString(), "--domain", domain.toString(), "(cat tom)");
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains(inconsistent + ": error: the knowledge is inconsistent"), r::toString);
    assertTrue(!r.err().contains("<input>"), r::toString);
  }

  /** Whether {@code err} has a line {@code FILE:LINE:COLUMN: text...}: a rule's diagnostic is where it is written. */
  private static boolean placed(String err, Path file, String text) {
    return java.util.regex.Pattern.compile("(?m)^" + java.util.regex.Pattern.quote(file.toString()) + ":\\d+:\\d+: "
        + java.util.regex.Pattern.quote(text)).matcher(err).find();
  }

  /** One deadline for the command: a SHACL-AF rule whose one query is a cross product stops at it. */
  @Test
  void theTimeoutBoundsASlowShaclRule() throws IOException {
    StringBuilder kb = new StringBuilder(ANIMALS).append("""
        @prefix sh: <http://www.w3.org/ns/shacl#> .
        <urn:ex:likes> <uri:pddls#establishedWith> <urn:ex:Slow> .
        <urn:ex:Slow> a sh:NodeShape ; sh:targetNode <urn:ex:tom> ; sh:rule [ a sh:SPARQLRule ;
          sh:construct "CONSTRUCT { $this <urn:ex:likes> ?z } WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i . ?j ?k ?z }" ] .
        """);
    for (int i = 0; i < 300; i++) {
      kb.append("<urn:ex:n").append(i).append("> <urn:ex:near> <urn:ex:m").append(i).append("> .\n");
    }
    Path file = write("slow.ttl", kb.toString());
    Path domain = write("animals.pddls", ANIMALS_DOMAIN);
    CliRun r = org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(java.time.Duration.ofSeconds(90),
        () -> CliRun.run("ask", "--kb", file.toString(), "--domain", domain.toString(), "--timeout", "15",
            "(likes tom rex)"));
    assertEquals(2, r.exitCode(), r::toString);
    assertEquals("", r.out(), r::toString);
    assertTrue(r.err().contains("[cp-timeout]") && r.err().contains("raise --timeout (now 15 s)"), r::toString);
  }

  /**
   * The "hard ontology" of pddls-reasoning's ReasoningFailuresTest ({@code Generated.hardTBox}, test code of
   * another module, hence repeated here): every class has an existential successor that is a disjunction of
   * its neighbours, with a functional property, so HermiT's classification builds many large models.
   */
  private static String hardTBox(int n) {
    StringBuilder sb = new StringBuilder("@prefix ex: <http://example.org/gen#> ."
        + " @prefix owl: <http://www.w3.org/2002/07/owl#> . @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
        + "ex:r a owl:ObjectProperty , owl:FunctionalProperty . ex:s a owl:ObjectProperty .\n");
    for (int i = 0; i < n; i++) {
      sb.append("ex:C").append(i).append(" a owl:Class ; rdfs:subClassOf [ a owl:Restriction ; owl:onProperty ex:s ;")
          .append(" owl:someValuesFrom [ owl:unionOf ( ex:C").append((i + 1) % n).append(" ex:C").append((i + 7) % n)
          .append(" ) ] ] , [ a owl:Restriction ; owl:onProperty ex:r ; owl:someValuesFrom ex:C")
          .append((i * 3 + 1) % n).append(" ] .\n");
    }
    return sb.toString();
  }

  private Path write(String name, String text) throws IOException {
    return Files.writeString(dir.resolve(name), text);
  }
}
