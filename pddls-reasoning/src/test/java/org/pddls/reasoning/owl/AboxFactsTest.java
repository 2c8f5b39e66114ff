package org.pddls.reasoning.owl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * A problem's plain ABox facts (types, named individuals, object property assertions; given to HermiT
 * without the OWL API's RDF parser) entail what the same facts entail through the parser: an annotation,
 * which entails nothing, sends the whole graph through the parser. Asking twice, and asking again after
 * other facts, gives the same answers (the warm reasoner answers repeated questions from memory).
 */
class AboxFactsTest {

  private final OwlInferences owl = OwlReasoner.create(ReasonerSettings.DEFAULT)
      .prepare(KnowledgeBase.builder().add(Stacking.ontology()).build(ErrorHandler.silent()), ErrorHandler.silent());

  @Test
  void plainFactsEntailWhatTheParsedOnesDo() {
    Graph plain = facts();
    Graph parsed = facts();
    parsed.add(Triple.create(Stacking.iri("cone"), RDFS.label.asNode(), NodeFactory.createLiteralString("cone")));
    Set<Triple> viaDirect = Set.copyOf(owl.materialize(plain).find().toList());
    Set<Triple> viaParser = Set.copyOf(owl.materialize(parsed).find().toList());
    assertEquals(viaParser, viaDirect);
    assertTrue(viaDirect.contains(Stacking.cannot("cup", "cone")), viaDirect.toString());
    assertTrue(viaDirect.contains(Stacking.type("cone", "SharpHeadObject")), viaDirect.toString());
  }

  @Test
  void factsTypedByAPunnedClassEntailWhatTheParsedOnesDo() throws IOException {
    // IBM's ontology types its classes owl:Thing too (shapes:Hole rdf:type owl:Thing): a class that is
    // also an individual must still give class assertions, the same as the OWL API's parser gives.
    String punned = Files.readString(Stacking.ontology())
        + "\n<" + Stacking.ST + "Pyramid> a <" + OWL.Thing.getURI() + "> .\n";
    OwlInferences withPunning = OwlReasoner.create(ReasonerSettings.DEFAULT).prepare(KnowledgeBase.builder()
        .add("punned.ttl", punned, KnowledgeFormat.TURTLE, Stacking.ST).build(ErrorHandler.silent()), ErrorHandler.silent());
    Graph plain = facts();
    Graph parsed = facts();
    parsed.add(Triple.create(Stacking.iri("cone"), RDFS.label.asNode(), NodeFactory.createLiteralString("cone")));
    Set<Triple> viaDirect = Set.copyOf(withPunning.materialize(plain).find().toList());
    assertEquals(Set.copyOf(withPunning.materialize(parsed).find().toList()), viaDirect);
    assertTrue(viaDirect.contains(Stacking.cannot("cup", "cone")), viaDirect.toString());
  }

  @Test
  void repeatedAndChangedQuestionsGiveTheSameAnswers() {
    List<String> individuals = List.of(Stacking.ST + "cup", Stacking.ST + "cone");
    Set<Triple> first = Set.copyOf(owl.materialize(facts(), individuals, null).find().toList());
    assertEquals(first, Set.copyOf(owl.materialize(facts(), individuals, null).find().toList()));
    Graph other = GraphMemFactory.createGraphMem2Basic();
    other.add(Stacking.type("cup", "Object"));
    other.add(Triple.create(Stacking.iri("cup"), RDF.type.asNode(), OWL.NamedIndividual.asNode()));
    Set<Triple> changed = Set.copyOf(owl.materialize(other, individuals, null).find().toList());
    assertTrue(!changed.contains(Stacking.cannot("cup", "cone")), changed.toString());
    assertEquals(first, Set.copyOf(owl.materialize(facts(), individuals, null).find().toList()));
  }

  /** A cup (an object) on a cone (a pyramid): the cup cannot be on top of the cone. */
  private static Graph facts() {
    Graph g = GraphMemFactory.createGraphMem2Basic();
    for (String x : List.of("cup", "cone")) {
      g.add(Triple.create(Stacking.iri(x), RDF.type.asNode(), OWL.NamedIndividual.asNode()));
    }
    g.add(Stacking.type("cup", "Object"));
    g.add(Stacking.type("cone", "Pyramid"));
    g.add(Triple.create(Stacking.iri("cup"), Stacking.iri("on"), Stacking.iri("cone")));
    return g;
  }
}
