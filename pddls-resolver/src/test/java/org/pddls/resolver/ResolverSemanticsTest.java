package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.resolver.Inputs.added;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.pddls.core.model.Action;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.TypedName;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;

/** Type filling, unification, merging, importing and reuse over the inline workshop world. */
class ResolverSemanticsTest {

  private final Resolver resolver = Inputs.resolver(Workshop.kb());

  @Test
  void fillsUntypedObjectsWithTheMostSpecificBoundType() throws Exception {
    Resolution r = resolver.resolve(List.of(Workshop.workshop()), Workshop.problem("hammer1 bench - object", ""), null);
    assertEquals(List.of(TypedName.of("hammer1", "hammer"), TypedName.of("bench", "place")), r.problem().objects());
    assertEquals(List.of("hammer1:hammer", "bench:place"),
        r.filledTypes().stream().map(f -> f.object() + ":" + f.type()).toList());
    assertEquals("urn:ex:Hammer", r.filledTypes().get(0).typeIri());
    assertEquals(List.of("(near hammer1 bench)"), added(r));
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void namesBoundToOneIriBecomeTheFirstName() throws Exception {
    Resolution r = resolver.resolve(List.of(Workshop.workshop("close-to - ex:near", "(close-to ?t - tool ?p - place)")),
        Workshop.problem("hammer1 hammer2 - hammer bench - place", "(close-to hammer2 bench)"), null);
    assertEquals(List.of("near", "broken", "used"), r.domain().predicates().stream().map(PredicateDeclaration::name).toList());
    assertTrue(r.unifications().contains(new Unification("predicate", "near", List.of("near", "close-to"),
        List.of("urn:ex:near"), "same IRI")), r.unifications().toString());
    assertTrue(r.unifications().contains(new Unification("object", "hammer1", List.of("hammer1", "hammer2"),
        List.of("urn:ex:hammer1"), "same IRI")), r.unifications().toString());
    assertEquals(List.of(TypedName.of("hammer1", "hammer"), TypedName.of("bench", "place")), r.problem().objects());
    String init = PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.problem());
    assertTrue(init.contains("(near hammer1 bench)") && !init.contains("hammer2") && !init.contains("close-to"), init);
    assertEquals(List.of(), r.addedFacts(), "the own fact, renamed, is the entailed one");
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void namesBoundToEquivalentPropertiesAreUnified() throws Exception {
    Resolution r = resolver.resolve(List.of(Workshop.workshop("beside - ex:close", "(beside ?t - tool ?p - place)")),
        Workshop.problem("hammer1 - hammer bench - place", "(beside hammer1 bench)"), null);
    assertEquals(List.of(new Unification("predicate", "near", List.of("near", "beside"),
        List.of("urn:ex:near", "urn:ex:close"), "owl:equivalentProperty")), r.unifications());
    assertTrue(r.problem().init().stream().map(Object::toString).noneMatch(s -> s.contains("beside")));
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void twoVendorsDomainsMergeIntoTheOneTheProblemNames() throws Exception {
    Resolution r = resolver.resolve(List.of(Workshop.vendorB("", ""), Workshop.workshop()),
        Workshop.problem("workshop", "hammer1 - hammer bench - place", "", "(and (used hammer1) (fixed hammer1))"),
        null);
    assertEquals("workshop", r.domain().name());
    assertEquals(List.of("tool", "place", "hammer"), r.domain().types().stream().map(TypedName::name).toList());
    assertEquals(List.of("use", "fix"), r.domain().actions().stream().map(Action::name).toList());
    Action fix = r.domain().actions().get(1);
    assertEquals(List.of(TypedName.of("?i", "tool"), TypedName.of("?s", "place")), fix.parameters());
    assertTrue(PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.domain()).contains("(near ?i ?s)"));
    assertEquals(List.of("(near hammer1 bench)"), added(r));
    assertTrue(r.addedFacts().get(0).dynamic() == false);
    Inputs.assertPlainAndValid(r);
  }

  @Test
  void importsObjectsOnlyOnRequest() throws Exception {
    Resolver importing = Resolver.builder().knowledge(Workshop.kb())
        .settings(ResolverSettings.builder().importObjects(true).build()).build(null);
    Resolution r = importing.resolve(List.of(Workshop.workshop()),
        Workshop.problem("workshop", "bench - place", "", "(used bench)"), null);
    assertEquals(List.of("hammer1", "wrench"), r.importedObjects());
    assertEquals(List.of(TypedName.of("bench", "place"), TypedName.of("hammer1", "hammer"),
        TypedName.of("wrench", "tool")), r.problem().objects());
    assertEquals(List.of("(near hammer1 bench)"), added(r));
    assertEquals(List.of(), resolver.resolve(List.of(Workshop.workshop()),
        Workshop.problem("workshop", "bench - place", "", "(used bench)"), null).importedObjects());
  }

  @Test
  void oneResolverResolvesSeveralProblemsIndependently() {
    Resolution first = resolver.resolve(List.of(Workshop.workshop()),
        Workshop.problem("hammer1 wrench - tool bench - place", "(near wrench bench)"), null);
    Resolution second = resolver.resolve(List.of(Workshop.workshop()),
        Workshop.problem("wrench - tool bench - place", ""), null);
    Resolution again = resolver.resolve(List.of(Workshop.workshop()),
        Workshop.problem("hammer1 wrench - tool bench - place", "(near wrench bench)"), null);
    assertEquals(List.of("(near hammer1 bench)"), added(first));
    assertEquals(List.of(), added(second), "the first problem's (near wrench bench) did not stay");
    assertEquals(first, again);
  }

  @Test
  void factsOfPredicatesThatActionsChangeAreDynamic() throws Exception {
    org.pddls.core.model.Domain moving = Inputs.domain("moving.pddls", """
        (define (domain moving)
          (:requirements :strips :typing :semantics)
          (:context ex - urn:ex: tool - ex:Tool place - ex:Place near - ex:near)
          (:types tool place)
          (:predicates (near ?t - tool ?p - place))
          (:action take :parameters (?t - tool ?p - place) :precondition (near ?t ?p) :effect (not (near ?t ?p))))
        """);
    Resolution r = resolver.resolve(List.of(moving),
        Workshop.problem("moving", "hammer1 - tool bench - place", "", "(not (near hammer1 bench))"), null);
    assertEquals(List.of("(near hammer1 bench)"), added(r));
    assertEquals(r.addedFacts(), r.dynamicFacts());
    assertEquals(List.of(), r.staticFacts());
  }
}
