package org.pddls.reasoning.owl.internal;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.apache.jena.shared.PrefixMapping;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSource;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.manchestersyntax.renderer.ManchesterOWLSyntaxOWLObjectRendererImpl;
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

  /** "a.ttl, b.owl", "the added facts", or "" when unknown. */
  String sourceOf(OWLAxiom axiom) {
    Graph triples = triplesOf(axiom);
    // The knowledge's documents first, the added facts last, whatever order the triples come in.
    Set<String> names = new java.util.TreeSet<>();
    boolean[] added = {false};
    triples.find().forEachRemaining(t -> {
      if (t.getSubject().isBlank() || t.getObject().isBlank()) {
        return;
      }
      for (KnowledgeSource s : kb.sourcesOf(t)) {
        names.add(s.name());
      }
      added[0] |= extra != null && extra.contains(t);
    });
    java.util.List<String> all = new java.util.ArrayList<>(names);
    if (added[0]) {
      all.add("the added facts");
    }
    return String.join(", ", all);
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
