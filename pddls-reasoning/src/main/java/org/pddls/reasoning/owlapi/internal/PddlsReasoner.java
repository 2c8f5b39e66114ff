package org.pddls.reasoning.owlapi.internal;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.semanticweb.HermiT.Configuration;
import org.semanticweb.HermiT.Reasoner;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.AddAxiom;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLClass;
import org.semanticweb.owlapi.model.OWLClassExpression;
import org.semanticweb.owlapi.model.OWLDataProperty;
import org.semanticweb.owlapi.model.OWLDataPropertyExpression;
import org.semanticweb.owlapi.model.OWLLiteral;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLObjectPropertyExpression;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyChange;
import org.semanticweb.owlapi.model.OWLOntologyChangeListener;
import org.semanticweb.owlapi.model.OWLOntologyCreationException;
import org.semanticweb.owlapi.model.RemoveAxiom;
import org.semanticweb.owlapi.reasoner.BufferingMode;
import org.semanticweb.owlapi.reasoner.FreshEntityPolicy;
import org.semanticweb.owlapi.reasoner.IndividualNodeSetPolicy;
import org.semanticweb.owlapi.reasoner.InferenceType;
import org.semanticweb.owlapi.reasoner.Node;
import org.semanticweb.owlapi.reasoner.NodeSet;
import org.semanticweb.owlapi.reasoner.OWLReasoner;
import org.semanticweb.owlapi.reasoner.OWLReasonerConfiguration;
import org.semanticweb.owlapi.reasoner.ReasonerInternalException;
import org.semanticweb.owlapi.reasoner.ReasonerProgressMonitor;
import org.semanticweb.owlapi.reasoner.TimeOutException;
import org.semanticweb.owlapi.util.Version;

/**
 * HermiT over the root ontology's imports closure plus what its conditional predicates establish (see
 * {@link ConditionalPredicateStep}): every answer, the inferred property values, types and instances among
 * them, follows from both. Computed lazily on the first question after creation, {@link #flush()} (buffering)
 * or a change (non-buffering), from a copy of the axioms, so the root ontology is never changed. Calls are
 * serialized.
 */
public final class PddlsReasoner implements OWLReasoner {

  /** The CP step's bound when the configuration gives none (the OWL API's "no timeout" is Long.MAX_VALUE). */
  private static final Duration UNBOUNDED = Duration.ofDays(1);

  private final OWLOntology root;
  private final OWLReasonerConfiguration configuration;
  private final BufferingMode mode;
  private final List<OWLOntologyChange> pending = new ArrayList<>();
  private final OWLOntologyChangeListener listener = this::changed;
  /** The axioms answered over (buffering: as of creation or the last flush); null: take them afresh. */
  private Set<OWLAxiom> snapshot;
  private Reasoner hermit;
  private Set<OWLAxiom> established = Set.of();
  private boolean disposed;

  public PddlsReasoner(OWLOntology root, OWLReasonerConfiguration configuration, BufferingMode mode) {
    this.root = root;
    this.configuration = configuration;
    this.mode = mode;
    this.snapshot = mode == BufferingMode.BUFFERING ? closure() : null;
    root.getOWLOntologyManager().addOntologyChangeListener(listener);
  }

  private Set<OWLAxiom> closure() {
    Set<OWLAxiom> axioms = new LinkedHashSet<>();
    root.importsClosure().forEach(o -> o.axioms().forEach(axioms::add));
    return axioms;
  }

  private synchronized void changed(List<? extends OWLOntologyChange> changes) {
    Set<OWLOntology> closure = new LinkedHashSet<>();
    root.importsClosure().forEach(closure::add);
    List<OWLOntologyChange> relevant = changes.stream()
        .filter(c -> closure.contains(c.getOntology()))
        .map(c -> (OWLOntologyChange) c)
        .toList();
    if (relevant.isEmpty()) {
      return;
    }
    if (mode == BufferingMode.BUFFERING) {
      pending.addAll(relevant);
    } else {
      invalidate();
      snapshot = null;
    }
  }

  private void invalidate() {
    if (hermit != null) {
      hermit.dispose();
      hermit = null;
    }
  }

  /** The HermiT answering now, built if needed: OWL → CP over the axioms, then HermiT over them plus the facts. */
  private Reasoner current() {
    if (disposed) {
      throw new IllegalStateException("this reasoner was disposed");
    }
    if (hermit != null) {
      return hermit;
    }
    Set<OWLAxiom> axioms = snapshot != null ? snapshot : closure();
    snapshot = mode == BufferingMode.BUFFERING ? axioms : null;
    ReasonerProgressMonitor monitor = configuration.getProgressMonitor();
    monitor.reasonerTaskStarted("Establishing conditional predicates (OWL → CP)");
    try {
      established = ConditionalPredicateStep.establish(axioms, cpTimeout());
    } catch (InputException e) {
      throw translate(e);
    } finally {
      monitor.reasonerTaskStopped();
    }
    Set<OWLAxiom> all = new LinkedHashSet<>(axioms);
    all.addAll(established);
    try {
      OWLOntology augmented = OWLManager.createOWLOntologyManager().createOntology(all.stream());
      hermit = new Reasoner(hermitConfiguration(), augmented);
    } catch (OWLOntologyCreationException e) {
      throw new ReasonerInternalException(e);
    }
    return hermit;
  }

  private Duration cpTimeout() {
    long millis = configuration.getTimeOut();
    return millis <= 0 || millis >= UNBOUNDED.toMillis() ? UNBOUNDED : Duration.ofMillis(millis);
  }

  private Configuration hermitConfiguration() {
    Configuration c = new Configuration();
    c.reasonerProgressMonitor = configuration.getProgressMonitor();
    c.individualTaskTimeout = configuration.getTimeOut();
    c.freshEntityPolicy = configuration.getFreshEntityPolicy();
    c.individualNodeSetPolicy = configuration.getIndividualNodeSetPolicy();
    c.ignoreUnsupportedDatatypes = true;
    c.throwInconsistentOntologyException = true;
    return c;
  }

  private static RuntimeException translate(InputException e) {
    boolean timeout = e.diagnostics().stream().map(Diagnostic::code).anyMatch(c -> c.contains("timeout"));
    if (timeout) {
      TimeOutException t = new TimeOutException();
      t.initCause(e);
      return t;
    }
    return new ReasonerInternalException("conditional predicates: " + e.getMessage(), e);
  }

  /** The assertions the conditional predicates established in the last computation (with declarations). */
  public synchronized Set<OWLAxiom> establishedAxioms() {
    current();
    return established;
  }

  @Override
  public String getReasonerName() {
    return "PDDLS";
  }

  @Override
  public Version getReasonerVersion() {
    return new Version(0, 1, 0, 0);
  }

  @Override
  public BufferingMode getBufferingMode() {
    return mode;
  }

  @Override
  public synchronized void flush() {
    if (mode == BufferingMode.BUFFERING && !pending.isEmpty()) {
      pending.clear();
      snapshot = closure();
      invalidate();
    }
  }

  @Override
  public synchronized List<OWLOntologyChange> getPendingChanges() {
    return List.copyOf(pending);
  }

  @Override
  public synchronized Set<OWLAxiom> getPendingAxiomAdditions() {
    Set<OWLAxiom> out = new LinkedHashSet<>();
    pending.stream().filter(c -> c instanceof AddAxiom).forEach(c -> out.add(c.getAxiom()));
    return out;
  }

  @Override
  public synchronized Set<OWLAxiom> getPendingAxiomRemovals() {
    Set<OWLAxiom> out = new LinkedHashSet<>();
    pending.stream().filter(c -> c instanceof RemoveAxiom).forEach(c -> out.add(c.getAxiom()));
    return out;
  }

  @Override
  public OWLOntology getRootOntology() {
    return root;
  }

  @Override
  public void interrupt() {
    Reasoner h = hermit;
    if (h != null) {
      h.interrupt();
    }
  }

  @Override
  public synchronized void precomputeInferences(InferenceType... types) {
    current().precomputeInferences(types);
  }

  @Override
  public synchronized boolean isPrecomputed(InferenceType type) {
    return hermit != null && hermit.isPrecomputed(type);
  }

  @Override
  public Set<InferenceType> getPrecomputableInferenceTypes() {
    return Set.of(InferenceType.CLASS_HIERARCHY, InferenceType.OBJECT_PROPERTY_HIERARCHY,
        InferenceType.DATA_PROPERTY_HIERARCHY, InferenceType.CLASS_ASSERTIONS,
        InferenceType.OBJECT_PROPERTY_ASSERTIONS, InferenceType.SAME_INDIVIDUAL);
  }

  @Override
  public synchronized boolean isConsistent() {
    return current().isConsistent();
  }

  @Override
  public synchronized boolean isSatisfiable(OWLClassExpression ce) {
    return current().isSatisfiable(ce);
  }

  @Override
  public synchronized Node<OWLClass> getUnsatisfiableClasses() {
    return current().getUnsatisfiableClasses();
  }

  @Override
  public synchronized boolean isEntailed(OWLAxiom axiom) {
    return current().isEntailed(axiom);
  }

  @Override
  public synchronized boolean isEntailed(Set<? extends OWLAxiom> axioms) {
    return current().isEntailed(axioms);
  }

  @Override
  public synchronized boolean isEntailmentCheckingSupported(AxiomType<?> type) {
    return current().isEntailmentCheckingSupported(type);
  }

  @Override
  public synchronized Node<OWLClass> getTopClassNode() {
    return current().getTopClassNode();
  }

  @Override
  public synchronized Node<OWLClass> getBottomClassNode() {
    return current().getBottomClassNode();
  }

  @Override
  public synchronized NodeSet<OWLClass> getSubClasses(OWLClassExpression ce, boolean direct) {
    return current().getSubClasses(ce, direct);
  }

  @Override
  public synchronized NodeSet<OWLClass> getSuperClasses(OWLClassExpression ce, boolean direct) {
    return current().getSuperClasses(ce, direct);
  }

  @Override
  public synchronized Node<OWLClass> getEquivalentClasses(OWLClassExpression ce) {
    return current().getEquivalentClasses(ce);
  }

  @Override
  public synchronized NodeSet<OWLClass> getDisjointClasses(OWLClassExpression ce) {
    return current().getDisjointClasses(ce);
  }

  @Override
  public synchronized Node<OWLObjectPropertyExpression> getTopObjectPropertyNode() {
    return current().getTopObjectPropertyNode();
  }

  @Override
  public synchronized Node<OWLObjectPropertyExpression> getBottomObjectPropertyNode() {
    return current().getBottomObjectPropertyNode();
  }

  @Override
  public synchronized NodeSet<OWLObjectPropertyExpression> getSubObjectProperties(
      OWLObjectPropertyExpression pe, boolean direct) {
    return current().getSubObjectProperties(pe, direct);
  }

  @Override
  public synchronized NodeSet<OWLObjectPropertyExpression> getSuperObjectProperties(
      OWLObjectPropertyExpression pe, boolean direct) {
    return current().getSuperObjectProperties(pe, direct);
  }

  @Override
  public synchronized Node<OWLObjectPropertyExpression> getEquivalentObjectProperties(
      OWLObjectPropertyExpression pe) {
    return current().getEquivalentObjectProperties(pe);
  }

  @Override
  public synchronized NodeSet<OWLObjectPropertyExpression> getDisjointObjectProperties(
      OWLObjectPropertyExpression pe) {
    return current().getDisjointObjectProperties(pe);
  }

  @Override
  public synchronized Node<OWLObjectPropertyExpression> getInverseObjectProperties(
      OWLObjectPropertyExpression pe) {
    return current().getInverseObjectProperties(pe);
  }

  @Override
  public synchronized NodeSet<OWLClass> getObjectPropertyDomains(OWLObjectPropertyExpression pe, boolean direct) {
    return current().getObjectPropertyDomains(pe, direct);
  }

  @Override
  public synchronized NodeSet<OWLClass> getObjectPropertyRanges(OWLObjectPropertyExpression pe, boolean direct) {
    return current().getObjectPropertyRanges(pe, direct);
  }

  @Override
  public synchronized Node<OWLDataProperty> getTopDataPropertyNode() {
    return current().getTopDataPropertyNode();
  }

  @Override
  public synchronized Node<OWLDataProperty> getBottomDataPropertyNode() {
    return current().getBottomDataPropertyNode();
  }

  @Override
  public synchronized NodeSet<OWLDataProperty> getSubDataProperties(OWLDataProperty pe, boolean direct) {
    return current().getSubDataProperties(pe, direct);
  }

  @Override
  public synchronized NodeSet<OWLDataProperty> getSuperDataProperties(OWLDataProperty pe, boolean direct) {
    return current().getSuperDataProperties(pe, direct);
  }

  @Override
  public synchronized Node<OWLDataProperty> getEquivalentDataProperties(OWLDataProperty pe) {
    return current().getEquivalentDataProperties(pe);
  }

  @Override
  public synchronized NodeSet<OWLDataProperty> getDisjointDataProperties(OWLDataPropertyExpression pe) {
    return current().getDisjointDataProperties(pe);
  }

  @Override
  public synchronized NodeSet<OWLClass> getDataPropertyDomains(OWLDataProperty pe, boolean direct) {
    return current().getDataPropertyDomains(pe, direct);
  }

  @Override
  public synchronized NodeSet<OWLClass> getTypes(OWLNamedIndividual ind, boolean direct) {
    return current().getTypes(ind, direct);
  }

  @Override
  public synchronized NodeSet<OWLNamedIndividual> getInstances(OWLClassExpression ce, boolean direct) {
    return current().getInstances(ce, direct);
  }

  @Override
  public synchronized NodeSet<OWLNamedIndividual> getObjectPropertyValues(
      OWLNamedIndividual ind, OWLObjectPropertyExpression pe) {
    return current().getObjectPropertyValues(ind, pe);
  }

  @Override
  public synchronized Set<OWLLiteral> getDataPropertyValues(OWLNamedIndividual ind, OWLDataProperty pe) {
    return current().getDataPropertyValues(ind, pe);
  }

  @Override
  public synchronized Node<OWLNamedIndividual> getSameIndividuals(OWLNamedIndividual ind) {
    return current().getSameIndividuals(ind);
  }

  @Override
  public synchronized NodeSet<OWLNamedIndividual> getDifferentIndividuals(OWLNamedIndividual ind) {
    return current().getDifferentIndividuals(ind);
  }

  @Override
  public long getTimeOut() {
    return configuration.getTimeOut();
  }

  @Override
  public FreshEntityPolicy getFreshEntityPolicy() {
    return configuration.getFreshEntityPolicy();
  }

  @Override
  public IndividualNodeSetPolicy getIndividualNodeSetPolicy() {
    return configuration.getIndividualNodeSetPolicy();
  }

  @Override
  public synchronized void dispose() {
    root.getOWLOntologyManager().removeOntologyChangeListener(listener);
    invalidate();
    pending.clear();
    disposed = true;
  }
}
