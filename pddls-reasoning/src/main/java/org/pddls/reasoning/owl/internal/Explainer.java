package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.InconsistentKnowledgeException;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.semanticweb.HermiT.ReasonerFactory;
import org.semanticweb.owl.explanation.api.Explanation;
import org.semanticweb.owl.explanation.api.ExplanationGenerator;
import org.semanticweb.owl.explanation.api.ExplanationProgressMonitor;
import org.semanticweb.owl.explanation.impl.blackbox.checker.InconsistentOntologyExplanationGeneratorFactory;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLOntology;

/**
 * An inconsistency as an error that names one justification: a minimal set of axioms with no model
 * (owlexplanation's black-box algorithm over HermiT), each rendered with its source, found within the
 * explanation timeout — after it, the error is reported without axioms.
 */
final class Explainer {
  private Explainer() {}

  /** {@code watchdog}: the one of the reasoner over {@code ontology}, so that no other task reads it meanwhile. */
  static InconsistentKnowledgeException inconsistent(
      Watchdog watchdog, OWLOntology ontology, KnowledgeBase kb, Graph extra, Duration timeout) {
    List<String> axioms = new ArrayList<>();
    List<Diagnostic> diagnostics = new ArrayList<>();
    Set<OWLAxiom> justification = Set.of();
    String why = "";
    try {
      justification = watchdog.run("explanation", timeout, () -> {}, () -> justify(ontology, timeout));
    } catch (ReasoningTimeoutException e) {
      why = " (no explanation found within " + timeout.toMillis() + " ms)";
    } catch (RuntimeException e) {
      why = " (no explanation: " + e.getClass().getSimpleName() + ")";
    }
    diagnostics.add(
        Diagnostic.error(
            SourceSpan.at(ProfileCheck.label(kb), 0, 0),
            "inconsistent-knowledge",
            "the knowledge is inconsistent: it has no model" + why
                + (justification.isEmpty() ? "" : "; these " + justification.size() + " axioms together are responsible:"),
            justification.isEmpty()
                ? "look for axioms that contradict each other (disjoint classes, functional properties, negative"
                    + " assertions), e.g. with an OWL editor's explanation"
                : "remove or correct one of the axioms listed"));
    AxiomText text = new AxiomText(kb, extra);
    List<OWLAxiom> sorted = justification.stream()
        .sorted(Comparator.comparing(Object::toString)).collect(Collectors.toList());
    for (OWLAxiom a : sorted) {
      String rendered = text.render(a);
      SourceSpan place = text.placeOf(a);
      axioms.add(rendered);
      diagnostics.add(
          Diagnostic.error(place, "inconsistency-axiom", "  " + rendered, place.file().isEmpty() ? "source not known" : ""));
    }
    return new InconsistentKnowledgeException(diagnostics, axioms);
  }

  private static Set<OWLAxiom> justify(OWLOntology ontology, Duration timeout) {
    OWLDataFactory df = ontology.getOWLOntologyManager().getOWLDataFactory();
    long deadline = System.nanoTime() + timeout.toNanos();
    ExplanationProgressMonitor<OWLAxiom> monitor =
        new ExplanationProgressMonitor<>() {
          @Override
          public void foundExplanation(
              ExplanationGenerator<OWLAxiom> g, Explanation<OWLAxiom> e, Set<Explanation<OWLAxiom>> all) {}

          @Override
          public boolean isCancelled() {
            return Thread.currentThread().isInterrupted() || System.nanoTime() > deadline;
          }
        };
    InconsistentOntologyExplanationGeneratorFactory factory =
        new InconsistentOntologyExplanationGeneratorFactory(
            new ReasonerFactory(), df, OWLManager::createOWLOntologyManager, timeout.toMillis());
    Set<OWLAxiom> logical =
        ontology.axioms().filter(a -> a.isLogicalAxiom() || a.isOfType(AxiomType.DECLARATION))
            .collect(Collectors.toSet());
    ExplanationGenerator<OWLAxiom> generator = factory.createExplanationGenerator(logical, monitor);
    Set<Explanation<OWLAxiom>> found =
        generator.getExplanations(df.getOWLSubClassOfAxiom(df.getOWLThing(), df.getOWLNothing()), 1);
    return found.stream()
        .findFirst()
        .map(e -> e.getAxioms().stream().filter(OWLAxiom::isLogicalAxiom).collect(Collectors.toSet()))
        .orElse(Set.of());
  }
}
