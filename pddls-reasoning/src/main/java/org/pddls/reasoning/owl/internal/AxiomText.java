package org.pddls.reasoning.owl.internal;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.shared.PrefixMapping;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSource;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.pddls.reasoning.kb.internal.TriplePositions;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.manchestersyntax.renderer.ManchesterOWLSyntaxOWLObjectRendererImpl;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;

/**
 * Axioms for people: Manchester syntax with the knowledge base's prefixes ({@code st:book Type st:Object}),
 * and the documents that assert them. The source is found by mapping the one axiom back to triples (the
 * OWL API's mapping) and looking its ground triples up in the knowledge base; an axiom whose triples all
 * involve blank nodes has no known source.
 */
final class AxiomText {

  private final ManchesterOWLSyntaxOWLObjectRendererImpl renderer = new ManchesterOWLSyntaxOWLObjectRendererImpl();
  private final KnowledgeBase kb;
  private final Graph extra;

  AxiomText(KnowledgeBase kb, Graph extra) {
    this.kb = kb;
    this.extra = extra;
    PrefixMapping prefixes = kb.graph().getPrefixMapping();
    renderer.setShortFormProvider(
        entity -> {
          String iri = entity.getIRI().toString();
          String s = prefixes.shortForm(iri);
          return s.equals(iri) ? "<" + iri + ">" : s;
        });
  }

  String render(OWLAxiom axiom) {
    return renderer.render(axiom.getAxiomWithoutAnnotations()).replaceAll("\\s+", " ").strip();
  }

  /**
   * Where the axiom is asserted: "a.ttl, b.owl", "the added facts", or no place when unknown; a document's line
   * and column when one document alone asserts it. The triples of the axiom's declarations are not its own:
   * the OWL API writes a class assertion with the declaration of its class, and the class is declared in
   * the ontology, not where the assertion is.
   */
  SourceSpan placeOf(OWLAxiom axiom) {
    Graph triples = triplesOf(axiom);
    boolean declaration = axiom.isOfType(AxiomType.DECLARATION);
    // The knowledge's documents first, the added facts last, whatever order the triples come in.
    Map<String, KnowledgeSource> byName = new TreeMap<>();
    List<Triple> own = new ArrayList<>();
    boolean added = false;
    for (Triple t : triples.find().toList()) {
      if (t.getSubject().isBlank() || t.getObject().isBlank() || (!declaration && InertFacts.declaration(t))) {
        continue;
      }
      own.add(t);
      for (KnowledgeSource s : kb.sourcesOf(t)) {
        byName.putIfAbsent(s.name(), s);
      }
      added |= extra != null && extra.contains(t);
    }
    if (byName.size() == 1 && !added) {
      Set<Triple> wanted = Set.copyOf(own);
      return TriplePositions.locate(byName.values().iterator().next(), wanted::contains);
    }
    List<String> all = new ArrayList<>(byName.keySet());
    if (added) {
      all.add("the added facts");
    }
    return all.isEmpty() ? SourceSpan.NONE : SourceSpan.at(String.join(", ", all), 0, 0);
  }


  private static Graph triplesOf(OWLAxiom axiom) {
    OWLOntologyManager m = OfflineOwlApi.manager();
    Graph g = Graphs.newGraph();
    try {
      OWLOntology o = m.createOntology(Set.of(axiom));
      ByteArrayOutputStream out = new ByteArrayOutputStream();
      m.saveOntology(o, new TurtleDocumentFormat(), out);
      RDFParser.create().source(new ByteArrayInputStream(out.toByteArray())).lang(Lang.TURTLE).parse(g);
    } catch (Exception e) {
      // provenance is a courtesy: an axiom that does not map back simply has no known source
    }
    return g;
  }
}
