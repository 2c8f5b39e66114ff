package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The preload's guess: OWL constructs or OWL syntaxes preload HermiT, RDFS-like Turtle does not. */
class OwlNeedHintTest {

  @TempDir Path dir;

  @Test
  void readsEveryFormOfTheKbOption() {
    assertEquals(List.of(Path.of("a.ttl"), Path.of("b.ttl"), Path.of("c.ttl")),
        OwlNeedHint.knowledgeFiles(new String[] {"resolve", "--kb", "a.ttl,b.ttl", "--kb=c.ttl", "--out", "x"}));
  }

  @Test
  void rdfsLikeTurtleNeedsNoHermitButRestrictionsAndOwlSyntaxesDo() throws Exception {
    Path plain = Files.writeString(dir.resolve("plain.ttl"), """
        @prefix owl: <http://www.w3.org/2002/07/owl#> . @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
        <uri:p> a owl:ObjectProperty , owl:FunctionalProperty ; rdfs:domain <uri:A> ; owl:inverseOf <uri:q> .
        <uri:A> a owl:Class ; rdfs:subClassOf owl:Thing , [ owl:onProperty <uri:p> ; owl:hasValue <uri:v> ] ;
          owl:disjointWith <uri:B> ; rdfs:label "range" .
        """);
    Path rich = Files.writeString(dir.resolve("rich.ttl"), """
        @prefix owl: <http://www.w3.org/2002/07/owl#> .
        <uri:A> owl:equivalentClass [ owl:someValuesFrom <uri:B> ] .
        """);
    Path owl = Files.writeString(dir.resolve("k.owl"), "<rdf:RDF/>");
    assertFalse(OwlNeedHint.needsOwl(new String[] {"resolve", "--kb", plain.toString()}));
    assertTrue(OwlNeedHint.needsOwl(new String[] {"resolve", "--kb", plain.toString(), "--kb", rich.toString()}));
    assertTrue(OwlNeedHint.needsOwl(new String[] {"ask", "--kb=" + owl}));
    assertTrue(OwlNeedHint.needsOwl(new String[] {"resolve", "--kb", dir.resolve("missing.ttl").toString()}));
  }

  /** The launcher picks its class cache by the same constructs: one pattern, written twice, kept equal. */
  @Test
  void theLauncherGrepsForTheSameConstructs() throws Exception {
    String launcher = Files.readString(Path.of("src/main/dist/pddls"));
    assertTrue(launcher.contains("owl_constructs='" + OwlNeedHint.CONSTRUCTS_ERE + "'"),
        "src/main/dist/pddls must hold OwlNeedHint.CONSTRUCTS_ERE as owl_constructs");
  }
}
