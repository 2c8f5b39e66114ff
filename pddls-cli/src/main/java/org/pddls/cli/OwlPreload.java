package org.pddls.cli;

import org.semanticweb.owlapi.apibinding.OWLManager;

/**
 * Starts the OWL API and HermiT (classes and their initialization only). A class of its own, so that
 * {@link StartupPreload} loads no OWL API class unless it calls this.
 */
final class OwlPreload {

  private OwlPreload() {}

  static void run() {
    try {
      OWLManager.createOWLOntologyManager().createOntology();
      Class.forName("org.semanticweb.HermiT.Reasoner", true, OwlPreload.class.getClassLoader());
    } catch (RuntimeException | LinkageError | ClassNotFoundException
        | org.semanticweb.owlapi.model.OWLOntologyCreationException e) {
      // The command meets the same problem where it can report it.
    }
  }
}
