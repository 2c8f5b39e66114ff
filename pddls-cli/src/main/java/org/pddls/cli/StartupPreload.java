package org.pddls.cli;

import java.util.Set;
import org.semanticweb.owlapi.apibinding.OWLManager;

/**
 * For the commands that read knowledge, initializes the OWL API and HermiT on a daemon thread while the main
 * thread sets up picocli, reads the PDDL files and starts Jena: on a cold start that initialization is a large
 * part of the run, and the second core is otherwise mostly idle then. Only classes are prepared, nothing of the
 * command's own, and class initialization is thread-safe (a thread that needs a class another is initializing
 * waits for it). Not Jena: {@code JenaSystem.init()} marks itself done when it starts, so a second thread
 * calling it meanwhile would go on with Jena half set up. Whatever fails here fails again, and is reported,
 * where the command itself meets it.
 */
final class StartupPreload {

  private static final Set<String> READ_KNOWLEDGE = Set.of("resolve", "plan", "ask");

  private StartupPreload() {}

  static void startFor(String[] args) {
    if (args.length == 0 || !READ_KNOWLEDGE.contains(args[0])) {
      return;
    }
    Thread t = new Thread(StartupPreload::prepare, "pddls-preload");
    t.setDaemon(true);
    t.start();
  }

  private static void prepare() {
    try {
      OWLManager.createOWLOntologyManager().createOntology();
      Class.forName("org.semanticweb.HermiT.Reasoner", true, StartupPreload.class.getClassLoader());
    } catch (RuntimeException | LinkageError | ClassNotFoundException
        | org.semanticweb.owlapi.model.OWLOntologyCreationException e) {
      // The command meets the same problem where it can report it.
    }
  }
}
