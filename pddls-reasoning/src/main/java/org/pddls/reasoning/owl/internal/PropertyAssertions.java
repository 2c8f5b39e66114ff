package org.pddls.reasoning.owl.internal;

import java.util.Collection;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.BiConsumer;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.semanticweb.HermiT.Reasoner;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLClass;
import org.semanticweb.owlapi.model.OWLClassExpression;
import org.semanticweb.owlapi.model.OWLDataFactory;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLObjectProperty;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.parameters.Imports;

/**
 * The object property assertions among a set S of individuals, per property by one of two strategies.
 *
 * <ul>
 *   <li><b>Pairs</b> (|S|² ≤ {@link ReasonerSettings#maxPairQuestions()} and S less than {@link
 *       ReasonerSettings#enumerationShare()} of the ontology's individuals): each candidate (a, b) ∈ S × S is
 *       one {@code isEntailed(ObjectPropertyAssertion(p, a, b))}, which HermiT answers from the pair's known
 *       or possible status in its initial model and, when only possible, one tableau test for that pair.
 *   <li><b>Enumeration</b> otherwise: {@code getObjectPropertyValues(a, p)} per a ∈ S, for which HermiT
 *       computes every instance of {@code p} over the whole ABox on the first call (n² for a property like
 *       the stacking ontology's top chain), then answers from that cache.
 * </ul>
 *
 * <p>Candidates are pruned by necessary conditions only, so nothing entailed is lost: a property no logical
 * axiom mentions (declarations and annotations do not count) has no instances in a consistent ontology; a
 * pair already asserted is not asked (it would be dropped as asserted); and if {@code p} or a super-property
 * has a named class D as an asserted domain (range), a pair whose a (b) is not inferred to be a D cannot be
 * an instance, since p(a, b) entails D(a).
 */
final class PropertyAssertions {

  /** Reports one inferred assertion (a, p, b). */
  interface Sink {
    void add(OWLNamedIndividual a, OWLObjectProperty p, OWLNamedIndividual b);
  }

  private final Reasoner reasoner;
  private final OWLOntology ontology;
  private final ReasonerSettings settings;
  private final Map<OWLNamedIndividual, Set<OWLClass>> types;
  private final Sink sink;

  /** {@code types}: the inferred named classes of every individual of S (the Materializer has them). */
  PropertyAssertions(Reasoner reasoner, OWLOntology ontology, ReasonerSettings settings,
      Map<OWLNamedIndividual, Set<OWLClass>> types, Sink sink) {
    this.reasoner = reasoner;
    this.ontology = ontology;
    this.settings = settings;
    this.types = types;
    this.sink = sink;
  }

  /** Whether the pairs of {@code individuals} are decided one by one rather than by enumeration. */
  boolean pairwise(Collection<OWLNamedIndividual> individuals, long ontologyIndividuals) {
    long s = individuals.size();
    return s * s <= settings.maxPairQuestions() && s < settings.enumerationShare() * ontologyIndividuals;
  }

  void run(List<OWLObjectProperty> properties, Set<OWLNamedIndividual> individuals, long ontologyIndividuals,
      BiConsumer<OWLNamedIndividual, OWLObjectProperty> enumerate, PairFilter asserted) {
    boolean pairwise = pairwise(individuals, ontologyIndividuals);
    OWLDataFactory df = ontology.getOWLOntologyManager().getOWLDataFactory();
    for (OWLObjectProperty p : properties) {
      if (!mentioned(p)) {
        continue;
      }
      if (!pairwise) {
        individuals.forEach(a -> enumerate.accept(a, p));
        continue;
      }
      Set<OWLClass> domains = named(p, AxiomType.OBJECT_PROPERTY_DOMAIN);
      Set<OWLClass> ranges = named(p, AxiomType.OBJECT_PROPERTY_RANGE);
      for (OWLNamedIndividual a : individuals) {
        if (!types.getOrDefault(a, Set.of()).containsAll(domains)) {
          continue;
        }
        for (OWLNamedIndividual b : individuals) {
          checkInterrupted();
          if (!types.getOrDefault(b, Set.of()).containsAll(ranges) || asserted.test(a, p, b)) {
            continue;
          }
          // Asked as a class assertion, a ∈ ∃p.{b}: one tableau test over the ABox. The equivalent
          // ObjectPropertyAssertion question goes through HermiT's property instance manager, whose first use
          // computes the known and possible instances of every property over the whole ABox.
          if (reasoner.isEntailed(df.getOWLClassAssertionAxiom(
              df.getOWLObjectSomeValuesFrom(p, df.getOWLObjectOneOf(b)), a))) {
            sink.add(a, p, b);
          }
        }
      }
    }
  }

  /** Whether (a, p, b) is asserted (then it is not asked). */
  interface PairFilter {
    boolean test(OWLNamedIndividual a, OWLObjectProperty p, OWLNamedIndividual b);
  }

  /** Some logical axiom mentions {@code p}: otherwise it has no instances. */
  private boolean mentioned(OWLObjectProperty p) {
    return ontology.referencingAxioms(p, Imports.INCLUDED).anyMatch(OWLAxiom::isLogicalAxiom);
  }

  /**
   * The named classes asserted as domain (range) of {@code p} or of one of its inferred super-properties:
   * each is a necessary type of every subject (object) of {@code p}.
   */
  private Set<OWLClass> named(OWLObjectProperty p, AxiomType<?> kind) {
    Set<OWLObjectProperty> props = new HashSet<>();
    props.add(p);
    reasoner.getSuperObjectProperties(p, false).entities()
        .filter(q -> q.isNamed() && !q.isOWLTopObjectProperty())
        .forEach(q -> props.add(q.asOWLObjectProperty()));
    return props.stream()
        .flatMap(q -> kind == AxiomType.OBJECT_PROPERTY_DOMAIN
            ? ontology.importsClosure().flatMap(o -> o.objectPropertyDomainAxioms(q))
                .map(ax -> (OWLClassExpression) ax.getDomain())
            : ontology.importsClosure().flatMap(o -> o.objectPropertyRangeAxioms(q))
                .map(ax -> (OWLClassExpression) ax.getRange()))
        .flatMap(c -> c.isOWLClass() && !c.isOWLThing() ? Stream.of(c.asOWLClass()) : Stream.empty())
        .collect(Collectors.toSet());
  }

  private static void checkInterrupted() {
    if (Thread.currentThread().isInterrupted()) {
      throw new org.semanticweb.owlapi.reasoner.ReasonerInterruptedException("interrupted");
    }
  }
}
