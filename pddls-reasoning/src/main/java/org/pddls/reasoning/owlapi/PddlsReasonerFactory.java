package org.pddls.reasoning.owlapi;

import org.pddls.reasoning.owlapi.internal.PddlsReasoner;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.reasoner.BufferingMode;
import org.semanticweb.owlapi.reasoner.OWLReasoner;
import org.semanticweb.owlapi.reasoner.OWLReasonerConfiguration;
import org.semanticweb.owlapi.reasoner.OWLReasonerFactory;
import org.semanticweb.owlapi.reasoner.SimpleConfiguration;

/**
 * PDDLS as an OWL API 5 reasoner: HermiT plus the facts that the ontology's conditional predicates ({@code p
 * pddls:establishedWith rule}) establish, in the order OWL → CP → OWL. Found by {@link java.util.ServiceLoader}
 * as an {@link OWLReasonerFactory}; its name is {@code PDDLS}.
 *
 * <pre>{@code
 * OWLReasoner reasoner = new PddlsReasonerFactory().createReasoner(ontology);
 * reasoner.getObjectPropertyValues(pillar, insertable);   // includes what the rule establishes
 * }</pre>
 *
 * <p>The configuration's timeout bounds each HermiT task and each rule ({@link
 * org.semanticweb.owlapi.reasoner.TimeOutException}); its progress monitor sees the rule step and HermiT's
 * tasks. A rule error is a {@link org.semanticweb.owlapi.reasoner.ReasonerInternalException} naming the rule.
 */
public final class PddlsReasonerFactory implements OWLReasonerFactory {

  public static final String NAME = "PDDLS";

  @Override
  public String getReasonerName() {
    return NAME;
  }

  @Override
  public OWLReasoner createNonBufferingReasoner(OWLOntology ontology) {
    return createNonBufferingReasoner(ontology, new SimpleConfiguration());
  }

  @Override
  public OWLReasoner createReasoner(OWLOntology ontology) {
    return createReasoner(ontology, new SimpleConfiguration());
  }

  @Override
  public OWLReasoner createNonBufferingReasoner(OWLOntology ontology, OWLReasonerConfiguration configuration) {
    return new PddlsReasoner(ontology, configuration, BufferingMode.NON_BUFFERING);
  }

  @Override
  public OWLReasoner createReasoner(OWLOntology ontology, OWLReasonerConfiguration configuration) {
    return new PddlsReasoner(ontology, configuration, BufferingMode.BUFFERING);
  }
}
