package org.pddls.reasoning.owlapi;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLObjectProperty;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyCreationException;
import org.semanticweb.owlapi.model.OWLOntologyManager;

/** Ontologies loaded as an OWL API user loads them: the OWL API's own parsers, one ontology per file. */
final class OwlApiFixtures {

  static final OWLDataFactory DF = OWLManager.getOWLDataFactory();
  static final OWLObjectProperty INSERTABLE = DF.getOWLObjectProperty("uri:cril/action/insertable");

  private OwlApiFixtures() {}

  static Path root() {
    String fixtures = System.getProperty("pddls.fixtures");
    Path p = fixtures != null ? Path.of(fixtures).resolve("../../..") : Path.of("..");
    return p.toAbsolutePath().normalize();
  }

  static Path example(String name) {
    return root().resolve("ontologies/examples").resolve(name);
  }

  /** A file of IBM's demo2; the test is skipped, saying why, when the folder is absent. */
  static Path peer(String name) {
    String dir = System.getProperty("pddls.peer", "../../shared/peer/ibm-pddls-demo2");
    Path p = Path.of(dir).resolve(name).toAbsolutePath().normalize();
    Assumptions.assumeTrue(Files.isReadable(p), "IBM's demo2 files are absent (system property pddls.peer): " + p);
    return p;
  }

  static OWLNamedIndividual demo2(String local) {
    return DF.getOWLNamedIndividual("uri:cril/demo2/" + local);
  }

  /** The first file as the root ontology with the axioms of the others added, as a user merges files. */
  static OWLOntology load(Path... files) {
    OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
    try {
      OWLOntology root = manager.loadOntologyFromOntologyDocument(files[0].toFile());
      for (int i = 1; i < files.length; i++) {
        OWLOntology more = manager.loadOntologyFromOntologyDocument(files[i].toFile());
        root.addAxioms(more.axioms());
        manager.removeOntology(more);
      }
      return root;
    } catch (OWLOntologyCreationException e) {
      throw new AssertionError(e);
    }
  }

  static IRI iri(String iri) {
    return IRI.create(iri);
  }
}
