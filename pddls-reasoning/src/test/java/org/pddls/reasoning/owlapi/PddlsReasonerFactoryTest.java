package org.pddls.reasoning.owlapi;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.reasoning.owlapi.OwlApiFixtures.DF;
import static org.pddls.reasoning.owlapi.OwlApiFixtures.INSERTABLE;
import static org.pddls.reasoning.owlapi.OwlApiFixtures.demo2;
import static org.pddls.reasoning.owlapi.OwlApiFixtures.example;
import static org.pddls.reasoning.owlapi.OwlApiFixtures.load;
import static org.pddls.reasoning.owlapi.OwlApiFixtures.peer;

import java.util.ArrayList;
import java.util.List;
import java.util.ServiceLoader;
import java.util.Set;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLClass;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLObjectProperty;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.reasoner.BufferingMode;
import org.semanticweb.owlapi.reasoner.InferenceType;
import org.semanticweb.owlapi.reasoner.NullReasonerProgressMonitor;
import org.semanticweb.owlapi.reasoner.OWLReasoner;
import org.semanticweb.owlapi.reasoner.OWLReasonerFactory;
import org.semanticweb.owlapi.reasoner.SimpleConfiguration;
import org.semanticweb.owlapi.util.InferredObjectPropertyAxiomGenerator;
import org.semanticweb.owlapi.util.InferredOntologyGenerator;
import org.semanticweb.owlapi.util.InferredPropertyAssertionGenerator;

/** The paper's examples asked through the OWL API, as an OWL API application asks HermiT. */
class PddlsReasonerFactoryTest {

  private static final OWLNamedIndividual PILLAR_1 = demo2("CylindricalPillar_1");
  private static final OWLNamedIndividual HOLE_4 = demo2("CylindricalHole_4");
  private static final OWLNamedIndividual SQUARE_HOLE_6 = demo2("SquareHole_6");
  private static final OWLObjectProperty ACCEPTS = DF.getOWLObjectProperty("uri:cril/shapes#accepts");

  private static OWLOntology pegsAndHoles() {
    return load(example("pegs-and-holes.ttl"), example("pegs-and-holes-objects.ttl"));
  }

  private static Set<OWLNamedIndividual> values(OWLReasoner r, OWLNamedIndividual a, OWLObjectProperty p) {
    return r.getObjectPropertyValues(a, p).entities().collect(Collectors.toSet());
  }

  @Test
  void pegsAndHolesRuleFactIsAPropertyValueAndEntailed() {
    OWLReasoner reasoner = new PddlsReasonerFactory().createReasoner(pegsAndHoles());
    try {
      Set<OWLNamedIndividual> values = values(reasoner, PILLAR_1, INSERTABLE);
      assertTrue(values.contains(HOLE_4), values::toString);
      assertFalse(values.contains(SQUARE_HOLE_6), values::toString);
      assertTrue(reasoner.isEntailed(DF.getOWLObjectPropertyAssertionAxiom(INSERTABLE, PILLAR_1, HOLE_4)));
      assertFalse(reasoner.isEntailed(DF.getOWLObjectPropertyAssertionAxiom(INSERTABLE, PILLAR_1, SQUARE_HOLE_6)));
      // The second OWL step: the inverse of the established fact.
      assertTrue(values(reasoner, HOLE_4, ACCEPTS).contains(PILLAR_1));
      assertTrue(reasoner.isConsistent());
      assertEquals("PDDLS", reasoner.getReasonerName());
    } finally {
      reasoner.dispose();
    }
  }

  @Test
  void hermitAloneDoesNotKnowTheRuleFact() {
    OWLReasoner hermit = new org.semanticweb.HermiT.ReasonerFactory().createReasoner(pegsAndHoles());
    assertFalse(values(hermit, PILLAR_1, INSERTABLE).contains(HOLE_4),
        "the fact comes from the rule, not from OWL: the test above would pass without PDDLS otherwise");
    hermit.dispose();
  }

  @Test
  void stackingTypesAsHermit() {
    OWLOntology stacking = load(example("stacking.ttl"));
    OWLReasoner reasoner = new PddlsReasonerFactory().createNonBufferingReasoner(stacking);
    OWLNamedIndividual pyramid = DF.getOWLNamedIndividual("http://example.org/stacking#pyramid");
    OWLClass sharpHead = DF.getOWLClass("http://example.org/stacking#SharpHeadObject");
    assertTrue(reasoner.getTypes(pyramid, false).containsEntity(sharpHead));
    assertTrue(reasoner.getInstances(sharpHead, false).containsEntity(pyramid));
    assertTrue(reasoner.isEntailed(DF.getOWLClassAssertionAxiom(sharpHead, pyramid)));
    reasoner.dispose();
  }

  @Test
  void inferredOntologyGeneratorSavesTheRuleFacts() throws Exception {
    OWLReasoner reasoner = new PddlsReasonerFactory().createReasoner(pegsAndHoles());
    reasoner.precomputeInferences(InferenceType.CLASS_ASSERTIONS, InferenceType.OBJECT_PROPERTY_ASSERTIONS);
    OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
    OWLOntology inferred = manager.createOntology();
    new InferredOntologyGenerator(reasoner, List.of(new InferredPropertyAssertionGenerator(),
        new InferredObjectPropertyAxiomGenerator<>() {
          @Override
          protected void addAxioms(OWLObjectProperty entity, OWLReasoner r,
              org.semanticweb.owlapi.model.OWLDataFactory df,
              Set<org.semanticweb.owlapi.model.OWLObjectPropertyAxiom> result,
              Set<org.semanticweb.owlapi.model.OWLObjectPropertyExpression> nonSimple) {}

          @Override
          public String getLabel() {
            return "nothing";
          }
        })).fillOntology(manager.getOWLDataFactory(), inferred);
    assertTrue(inferred.containsAxiom(DF.getOWLObjectPropertyAssertionAxiom(INSERTABLE, PILLAR_1, HOLE_4)),
        "the saved inferences hold the established fact");
    assertTrue(inferred.containsAxiom(DF.getOWLObjectPropertyAssertionAxiom(ACCEPTS, HOLE_4, PILLAR_1)));
    assertFalse(inferred.containsAxiom(DF.getOWLObjectPropertyAssertionAxiom(INSERTABLE, PILLAR_1, SQUARE_HOLE_6)));
    reasoner.dispose();
  }

  @Test
  void bufferingReasonerSeesChangesAfterFlushOnly() {
    OWLOntology ontology = pegsAndHoles();
    OWLReasoner buffering = new PddlsReasonerFactory().createReasoner(ontology);
    OWLReasoner live = new PddlsReasonerFactory().createNonBufferingReasoner(ontology);
    assertEquals(BufferingMode.BUFFERING, buffering.getBufferingMode());
    assertEquals(BufferingMode.NON_BUFFERING, live.getBufferingMode());
    assertTrue(values(buffering, PILLAR_1, INSERTABLE).contains(HOLE_4));
    assertTrue(values(live, PILLAR_1, INSERTABLE).contains(HOLE_4));

    // The hole is no longer known to be a cylindrical hole: the rule no longer establishes the fact.
    OWLAxiom shape = ontology.classAssertionAxioms(HOLE_4).findFirst().orElseThrow();
    OWLAxiom other = DF.getOWLClassAssertionAxiom(DF.getOWLClass("uri:cril/shapes#Unknown"), HOLE_4);
    ontology.removeAxiom(shape);
    ontology.addAxiom(other);

    assertEquals(Set.of(other), buffering.getPendingAxiomAdditions());
    assertEquals(Set.of(shape), buffering.getPendingAxiomRemovals());
    assertTrue(values(buffering, PILLAR_1, INSERTABLE).contains(HOLE_4), "unflushed changes are not seen");
    assertFalse(values(live, PILLAR_1, INSERTABLE).contains(HOLE_4), "a non-buffering reasoner sees them");
    buffering.flush();
    assertTrue(buffering.getPendingChanges().isEmpty());
    assertFalse(values(buffering, PILLAR_1, INSERTABLE).contains(HOLE_4), "flushed");
    buffering.dispose();
    live.dispose();
    assertThrows(IllegalStateException.class, () -> buffering.isConsistent());
  }

  @Test
  void progressMonitorSeesTheRuleStepAndTimeoutIsHermits() {
    List<String> tasks = new ArrayList<>();
    var monitor = new NullReasonerProgressMonitor() {
      @Override
      public void reasonerTaskStarted(String name) {
        tasks.add(name);
      }
    };
    OWLReasoner reasoner = new PddlsReasonerFactory().createReasoner(pegsAndHoles(),
        new SimpleConfiguration(monitor, 30_000));
    assertEquals(30_000, reasoner.getTimeOut());
    reasoner.precomputeInferences(InferenceType.CLASS_HIERARCHY);
    assertTrue(tasks.stream().anyMatch(t -> t.contains("conditional predicates")), tasks::toString);
    assertTrue(tasks.size() > 1, () -> "HermiT's own tasks are reported too: " + tasks);
    reasoner.dispose();
  }

  @Test
  void foundByServiceLoader() {
    Set<String> names = ServiceLoader.load(OWLReasonerFactory.class).stream()
        .map(p -> p.get().getReasonerName()).collect(Collectors.toSet());
    assertTrue(names.contains("PDDLS"), names::toString);
  }

  @Test
  void ibmDemo2AsTheOwlApiParsesIt() {
    OWLOntology demo2 = load(peer("hole_onto.ttl"), peer("objects.ttl"));
    assertFalse(demo2.containsObjectPropertyInSignature(INSERTABLE.getIRI()),
        "IBM's example does not declare insertable an object property");
    OWLReasoner reasoner = new PddlsReasonerFactory().createReasoner(demo2);
    Set<OWLNamedIndividual> values = values(reasoner, PILLAR_1, INSERTABLE);
    assertEquals(Set.of(HOLE_4), values);
    assertEquals(Set.of(demo2("TriangularHole_5")), values(reasoner, demo2("TriangularPillar_2"), INSERTABLE));
    assertTrue(reasoner.isEntailed(DF.getOWLObjectPropertyAssertionAxiom(INSERTABLE, PILLAR_1, HOLE_4)));
    reasoner.dispose();
  }
}
