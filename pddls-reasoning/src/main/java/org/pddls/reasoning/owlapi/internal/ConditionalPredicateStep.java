package org.pddls.reasoning.owlapi.internal;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.compose.Union;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.ConditionalPredicates;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpResult;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyCreationException;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.OWLOntologyStorageException;

/**
 * The first OWL step and the CP step of OWL → CP → OWL over OWL API axioms: what the conditional predicates
 * of the axioms establish over their asserted and HermiT-inferred triples, as OWL assertions (the second OWL
 * step is the caller's HermiT over the axioms plus these). The one class of this package that knows the
 * project's knowledge-base, HermiT and rule types; everything else speaks the OWL API only.
 */
public final class ConditionalPredicateStep {

  private ConditionalPredicateStep() {}

  /**
   * The assertions the rules in {@code axioms} establish: {@code ObjectPropertyAssertion(p a b)} (with
   * {@code p} declared an object property) for a binary predicate, {@code ClassAssertion(p a)} (with {@code p}
   * declared a class) for a unary one. Empty when the axioms hold no rule or are inconsistent (the caller's
   * HermiT then says so).
   *
   * @param timeout the longest each reasoning task and each rule may take
   * @throws org.pddls.core.diag.InputException for a rule error, a timeout of the first OWL step
   */
  public static Set<OWLAxiom> establish(Set<OWLAxiom> axioms, Duration timeout) {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add("ontology", turtle(axioms), KnowledgeFormat.TURTLE, "urn:pddls:owlapi:")
        .build(ErrorHandler.silent());
    ConditionalPredicates cp = ConditionalPredicates.create(CpSettings.builder().timeout(timeout).build());
    List<ConditionalRule> rules = cp.discover(kb.graph(), ErrorHandler.silent());
    if (rules.isEmpty()) {
      return Set.of();
    }
    OwlInferences owl;
    try {
      owl = OwlReasoner.create(ReasonerSettings.builder().timeout(timeout).checkProfile(false).build()).prepare(kb);
    } catch (org.pddls.reasoning.owl.InconsistentKnowledgeException e) {
      return Set.of();
    }
    Graph data = new Union(kb.graph(), owl.inferred());
    CpResult result = cp.evaluate(data, rules, List.of(), ErrorHandler.silent());
    return asAxioms(result.facts());
  }

  private static Set<OWLAxiom> asAxioms(List<EstablishedFact> facts) {
    OWLDataFactory df = OWLManager.getOWLDataFactory();
    Set<OWLAxiom> out = new LinkedHashSet<>();
    for (EstablishedFact f : facts) {
      IRI p = IRI.create(f.predicate());
      List<Node> args = f.arguments();
      if (args.size() == 2) {
        out.add(df.getOWLDeclarationAxiom(df.getOWLObjectProperty(p)));
        out.add(df.getOWLObjectPropertyAssertionAxiom(df.getOWLObjectProperty(p),
            df.getOWLNamedIndividual(args.get(0).getURI()), df.getOWLNamedIndividual(args.get(1).getURI())));
      } else if (args.size() == 1) {
        out.add(df.getOWLDeclarationAxiom(df.getOWLClass(p)));
        out.add(df.getOWLClassAssertionAxiom(df.getOWLClass(p), df.getOWLNamedIndividual(args.get(0).getURI())));
      }
    }
    return out;
  }

  /** The axioms as Turtle, which the knowledge-base loader reads like any user's file. */
  private static String turtle(Set<OWLAxiom> axioms) {
    OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
    try {
      OWLOntology copy = manager.createOntology(axioms.stream());
      ByteArrayOutputStream out = new ByteArrayOutputStream();
      manager.saveOntology(copy, new TurtleDocumentFormat(), out);
      return out.toString(StandardCharsets.UTF_8);
    } catch (OWLOntologyCreationException | OWLOntologyStorageException e) {
      throw new IllegalStateException("cannot write the ontology as Turtle: " + e.getMessage(), e);
    }
  }
}
