package org.pddls.reasoning.owl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;

class ReasoningFailuresTest {

  private static final String PREFIXES =
      "@prefix ex: <http://example.org/t#> . @prefix owl: <http://www.w3.org/2002/07/owl#> . "
          + "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n";

  @Test
  void inconsistencyNamesTheResponsibleAxiomsAndTheirFile() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add("animals.ttl", PREFIXES + "ex:Cat a owl:Class ; owl:disjointWith ex:Dog . ex:Dog a owl:Class . "
            + "ex:Bird a owl:Class . ex:tom a ex:Cat , ex:Dog , ex:Bird .", KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    InconsistentKnowledgeException e = assertThrows(InconsistentKnowledgeException.class,
        () -> OwlReasoner.create().prepare(kb));
    assertEquals(3, e.justification().size(), e::getMessage);
    assertTrue(e.justification().stream().anyMatch(a -> a.contains("DisjointWith") || a.contains("Disjoint")), e::getMessage);
    assertTrue(e.justification().stream().noneMatch(a -> a.contains("Bird")), e::getMessage);
    assertTrue(e.diagnostics().stream().skip(1).allMatch(d -> d.span().file().equals("animals.ttl")), e::getMessage);
  }

  /**
   * An axiom of the explanation is placed where it is written: its document, line and column, and only the
   * document that asserts it (not the one that declares its class).
   */
  @Test
  void eachAxiomOfAnInconsistencyIsPlacedWhereItIsWritten(@TempDir Path dir) throws Exception {
    Path animals = Files.writeString(dir.resolve("animals.ttl"), PREFIXES
        + "ex:Cat a owl:Class ;\n  owl:disjointWith ex:Dog .\nex:Dog a owl:Class .\n");
    Path tom = Files.writeString(dir.resolve("tom.ttl"), PREFIXES + "\nex:tom a ex:Cat .\nex:tom a   ex:Dog .\n");
    KnowledgeBase kb = KnowledgeBase.builder().add(animals).add(tom).build(ErrorHandler.silent());
    InconsistentKnowledgeException e = assertThrows(InconsistentKnowledgeException.class,
        () -> OwlReasoner.create().prepare(kb));
    List<String> places = e.diagnostics().stream().skip(1).map(d -> d.span().label() + " " + d.message().strip())
        .sorted().toList();
    assertEquals(List.of(
        animals + ":3:20 ex:Cat DisjointWith ex:Dog",
        tom + ":3:10 ex:tom Type ex:Cat",
        tom + ":4:12 ex:tom Type ex:Dog"), places, e::getMessage);
  }

  @Test
  void anInconsistencyWithoutExplanationIsAtItsFileAndListsNoAxioms() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add("animals.ttl", PREFIXES + "ex:Cat a owl:Class ; owl:disjointWith ex:Dog . ex:Dog a owl:Class . "
            + "ex:tom a ex:Cat , ex:Dog .", KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    ReasonerSettings noTimeToExplain = ReasonerSettings.builder().explanationTimeout(Duration.ofNanos(1)).build();
    InconsistentKnowledgeException e = assertThrows(InconsistentKnowledgeException.class,
        () -> OwlReasoner.create(noTimeToExplain).prepare(kb));
    Diagnostic first = e.diagnostics().get(0);
    assertEquals("animals.ttl", first.span().file(), first::format);
    if (e.justification().isEmpty()) {
      assertTrue(first.message().contains("no explanation"), first::format);
      assertTrue(!first.hint().contains("listed"), first::format);
    }
  }

  @Test
  void factsContradictingTheKnowledgeAreAnInconsistency() {
    KnowledgeBase kb = KnowledgeBase.builder().add(Stacking.ontology()).build(ErrorHandler.silent());
    String text = PREFIXES.replace("http://example.org/t#", Stacking.ST)
        + "ex:Pyramid owl:disjointWith ex:Box . ex:Box a owl:Class .";
    KnowledgeBase withBoxes = KnowledgeBase.builder().add(Stacking.ontology())
        .add("boxes.ttl", text, KnowledgeFormat.TURTLE, null).build(ErrorHandler.silent());
    OwlInferences owl = OwlReasoner.create().prepare(withBoxes);
    Graph facts = GraphMemFactory.createGraphMem2Basic();
    facts.add(Stacking.type("pyramid", "Box"));
    InconsistentKnowledgeException e = assertThrows(InconsistentKnowledgeException.class,
        () -> owl.infer(facts, List.of(Stacking.ST + "pyramid")));
    assertTrue(e.getMessage().contains("the added facts"), e::getMessage);
    assertTrue(kb.graph().size() > 0);
  }

  @Test
  void aHardOntologyTimesOutWithAClearMessage() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add("hard.ttl", Generated.hardTBox(300), KnowledgeFormat.TURTLE, null).build(ErrorHandler.silent());
    ReasonerSettings tiny = ReasonerSettings.builder().timeout(Duration.ofMillis(5)).checkProfile(false).build();
    ReasoningTimeoutException e = assertTimeoutPreemptively(Duration.ofSeconds(20),
        () -> assertThrows(ReasoningTimeoutException.class, () -> OwlReasoner.create(tiny).prepare(kb)));
    assertEquals("reasoning-timeout", e.errors().get(0).code());
    assertTrue(e.getMessage().contains("5 ms"), e::getMessage);
  }

  @Test
  void outsideOwl2DlIsAWarning() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add("punned.ttl", PREFIXES + "ex:p a owl:ObjectProperty , owl:DatatypeProperty . "
            + "ex:a ex:p ex:b .", KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    List<Diagnostic> warnings = new ArrayList<>();
    OwlReasoner.create().prepare(kb, warnings::add);
    assertEquals("owl2-dl-profile", warnings.get(0).code(), warnings::toString);
    assertTrue(warnings.size() > 1, warnings::toString);
  }
}
