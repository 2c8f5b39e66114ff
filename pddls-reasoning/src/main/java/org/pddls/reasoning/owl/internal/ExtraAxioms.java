package org.pddls.reasoning.owl.internal;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.reasoner.ReasonerInterruptedException;

/**
 * The axioms a warm reasoner's ontology holds beyond its base: a call's facts. A change to another set is
 * applied in steps, and stops between two steps once its thread is interrupted (a {@link Watchdog} task past
 * its deadline): the OWL API indexes every axiom added or removed, time in proportion to the facts, and does
 * not look at interrupts itself. After a stop, {@link #held()} is exactly what the ontology holds, so the
 * next change starts from the truth. Used by one thread at a time (the watchdog's tasks).
 */
final class ExtraAxioms {

  /** Axioms per step: small enough that a stop comes soon after the interrupt. */
  static final int STEP = 1000;

  private final OWLOntologyManager manager;
  private final OWLOntology ontology;
  private final Set<OWLAxiom> held = new HashSet<>();

  ExtraAxioms(OWLOntologyManager manager, OWLOntology ontology) {
    this.manager = manager;
    this.ontology = ontology;
  }

  /** What the ontology holds beyond its base now. */
  Set<OWLAxiom> held() {
    return Set.copyOf(held);
  }

  boolean holds(Set<OWLAxiom> wanted) {
    return held.equals(wanted);
  }

  /** Removes what is held but not wanted, adds what is wanted but not held. */
  Change change(Set<OWLAxiom> wanted) {
    List<OWLAxiom> remove = new ArrayList<>();
    for (OWLAxiom a : held) {
      if (!wanted.contains(a)) {
        remove.add(a);
      }
    }
    List<OWLAxiom> add = new ArrayList<>();
    for (OWLAxiom a : wanted) {
      if (!held.contains(a)) {
        add.add(a);
      }
    }
    for (int i = 0; i < remove.size(); i += STEP) {
      List<OWLAxiom> step = remove.subList(i, Math.min(i + STEP, remove.size()));
      stopIfInterrupted();
      manager.removeAxioms(ontology, step.stream());
      step.forEach(held::remove);
    }
    for (int i = 0; i < add.size(); i += STEP) {
      List<OWLAxiom> step = add.subList(i, Math.min(i + STEP, add.size()));
      stopIfInterrupted();
      manager.addAxioms(ontology, step.stream());
      held.addAll(step);
    }
    return new Change(add, remove.size());
  }

  private static void stopIfInterrupted() {
    if (Thread.currentThread().isInterrupted()) {
      throw new ReasonerInterruptedException("the change of the ontology was interrupted");
    }
  }

  /** What one change did: the axioms added, how many were removed. */
  record Change(List<OWLAxiom> added, int removed) {}
}
