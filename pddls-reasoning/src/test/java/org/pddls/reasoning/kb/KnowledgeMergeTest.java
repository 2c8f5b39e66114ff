package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;

class KnowledgeMergeTest {

  private final KnowledgeBase kb =
      KnowledgeBase.builder()
          .add(KbFixtures.file("merge/classes.ttl"))
          .add(KbFixtures.file("merge/individuals.ofn"))
          .build(ErrorHandler.silent());

  @Test
  void filesMergeIntoOneGraph() {
    assertTrue(kb.graph().contains(tr("Box", RDFS.subClassOf.getURI(), "Container")));
    assertTrue(kb.graph().contains(tr("b1", RDF.type.getURI(), "Box")));
    assertEquals(2, kb.sources().size());
  }

  @Test
  void eachTripleKnowsItsFiles() {
    assertEquals(List.of("classes.ttl"), names(kb.sourcesOf(tr("Box", RDFS.subClassOf.getURI(), "Container"))));
    assertEquals(List.of("individuals.ofn"), names(kb.sourcesOf(tr("b1", RDF.type.getURI(), "Box"))));
    Triple both = Triple.create(KbFixtures.uri(KbFixtures.EX + "Box"), RDF.type.asNode(), OWL.Class.asNode());
    assertEquals(List.of("classes.ttl", "individuals.ofn"), names(kb.sourcesOf(both)));
    assertEquals(List.of(), kb.sourcesOf(tr("b1", RDF.type.getURI(), "Container")));
  }

  @Test
  void graphsAreReadOnly() {
    Triple t = tr("x", RDF.type.getURI(), "Box");
    assertThrows(RuntimeException.class, () -> kb.graph().add(t));
    assertThrows(RuntimeException.class, () -> kb.graphOf(kb.sources().get(0)).add(t));
  }

  private static Triple tr(String s, String p, String o) {
    return Triple.create(KbFixtures.uri(KbFixtures.EX + s), KbFixtures.uri(p), KbFixtures.uri(KbFixtures.EX + o));
  }

  private static List<String> names(List<KnowledgeSource> sources) {
    return sources.stream().map(s -> s.file().getFileName().toString()).toList();
  }
}
