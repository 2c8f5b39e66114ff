package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A {@code pddls resolve} whose knowledge lies in the structural fragment (shaped like IBM's demo2: classes
 * with section shapes as annotations, sizes, a SPARQL rule) loads no class of the OWL API and none of HermiT:
 * the cold start's saving depends on it. A JVM of its own with {@code -Xlog:class+load}; the same resolve with
 * knowledge with an {@code owl:someValuesFrom} restriction, which needs HermiT, is the control.
 */
class StructuralPathClassLoadTest {

  @TempDir Path dir;

  private static final String DOMAIN = """
      (define (domain cell)
        (:requirements :strips :typing)
        (:context insertable - uri:cril/action/insertable)
        (:types pillar hole)
        (:predicates (insertable ?p - pillar ?h - hole))
        (:action insert :parameters (?p - pillar ?h - hole)
          :precondition (insertable ?p ?h) :effect (not (insertable ?p ?h))))
      """;

  private static final String PROBLEM = """
      (define (problem cell-1) (:domain cell)
        (:context p1 - uri:cril/demo2/P1 h1 - uri:cril/demo2/H1 h2 - uri:cril/demo2/H2)
        (:objects p1 - pillar h1 h2 - hole)
        (:init)
        (:goal (and)))
      """;

  private static final String KNOWLEDGE = """
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix s: <uri:cril/shapes#> .
      @prefix pddls: <uri:pddls#> .
      s:Hole a owl:Thing .
      s:RoundPillar rdfs:subClassOf s:Pillar ; s:sectionShape s:Circle .
      s:RoundHole rdfs:subClassOf s:Hole ; s:sectionShape s:Circle .
      <uri:cril/demo2/P1> a s:RoundPillar ; s:size 2.0 .
      <uri:cril/demo2/H1> a s:RoundHole ; s:size 3.0 .
      <uri:cril/demo2/H2> a s:RoundHole ; s:size 1.0 .
      <uri:cril/action/insertable> pddls:establishedWith \"""
        PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
        PREFIX s: <uri:cril/shapes#>
        SELECT ?p ?h WHERE {
          ?p a ?pt . ?pt rdfs:subClassOf s:Pillar . ?pt s:sectionShape ?shape . ?p s:size ?ps .
          ?h a ?ht . ?ht rdfs:subClassOf s:Hole . ?ht s:sectionShape ?shape . ?h s:size ?hs .
          FILTER (?hs >= ?ps) }\"""@sparql .
      """;

  @Test
  void structuralKnowledgeLoadsNeitherTheOwlApiNorHermit() throws Exception {
    Path domain = Files.writeString(dir.resolve("domain.pddls"), DOMAIN);
    Path problem = Files.writeString(dir.resolve("problem.pddls"), PROBLEM);
    Path kb = Files.writeString(dir.resolve("knowledge.ttl"), KNOWLEDGE);
    String loaded = resolve(List.of("--domain", domain.toString(), "--problem", problem.toString(),
        "--kb", kb.toString()), dir.resolve("out"));
    assertTrue(Files.readString(dir.resolve("out/problem.pddl")).contains("(insertable p1 h1)"),
        Files.readString(dir.resolve("out/problem.pddl")));
    assertFalse(loaded.contains("org.semanticweb.owlapi."), () -> "an OWL API class was loaded:\n"
        + firstOf(loaded, "org.semanticweb.owlapi."));
    assertFalse(loaded.contains("org.semanticweb.HermiT."), () -> "a HermiT class was loaded:\n"
        + firstOf(loaded, "org.semanticweb.HermiT."));
    assertTrue(loaded.contains("org.apache.jena."), "the log lists the classes loaded");
  }

  @Test
  void thePapersExamplesLoadNeitherTheOwlApiNorHermit() throws Exception {
    for (String example : List.of("pegs-and-holes", "stacking")) {
      String loaded = resolve(Fixtures.example(example), dir.resolve(example));
      assertFalse(loaded.contains("org.semanticweb."), () -> example + ": an OWL API or HermiT class was loaded:\n"
          + firstOf(loaded, "org.semanticweb."));
    }
  }

  @Test
  void knowledgeThatNeedsHermitLoadsIt() throws Exception {
    Path domain = Files.writeString(dir.resolve("domain.pddls"), DOMAIN);
    Path problem = Files.writeString(dir.resolve("problem.pddls"), PROBLEM);
    Path kb = Files.writeString(dir.resolve("knowledge.ttl"), KNOWLEDGE
        + "s:Pillar owl:equivalentClass [ a owl:Restriction ; owl:onProperty s:shapeOf ;"
        + " owl:someValuesFrom s:Pillar ] .\n");
    String loaded = resolve(List.of("--domain", domain.toString(), "--problem", problem.toString(),
        "--kb", kb.toString()), dir.resolve("hermit"));
    assertTrue(loaded.contains("org.semanticweb.HermiT.Reasoner"), "HermiT answers an owl:someValuesFrom");
  }

  /** The first line naming {@code prefix} and the classes loaded just before it (what led to it). */
  private static String firstOf(String log, String prefix) {
    List<String> lines = log.lines().toList();
    for (int i = 0; i < lines.size(); i++) {
      if (lines.get(i).contains(prefix)) {
        return String.join("\n", lines.subList(Math.max(0, i - 12), i + 1));
      }
    }
    return "";
  }

  /** The classes a resolve loads, as {@code -Xlog:class+load} lists them. */
  private String resolve(List<String> inputs, Path out) throws Exception {
    Path log = dir.resolve("classes-" + out.getFileName() + ".log");
    List<String> command = new java.util.ArrayList<>(List.of(
        Path.of(System.getProperty("java.home"), "bin", "java").toString(),
        "-Xlog:class+load=info:file=" + log, "-cp", System.getProperty("java.class.path"),
        "org.pddls.cli.PddlsCommand", "resolve", "--quiet", "--out", out.toString()));
    command.addAll(inputs);
    Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
    String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
    assertTrue(p.waitFor(120, TimeUnit.SECONDS), "resolve finished");
    assertEquals(0, p.exitValue(), output);
    return Files.readString(log);
  }
}
