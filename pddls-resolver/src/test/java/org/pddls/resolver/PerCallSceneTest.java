package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.pddls.resolver.Inputs.added;

import java.nio.file.Files;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.reasoning.kb.KnowledgeFormat;

/**
 * A control loop's calls: the common-sense knowledge in the resolver, the objects' shapes and sizes in the
 * scene of each call only; a budget and a cancellation per call; one resolver per thread.
 */
class PerCallSceneTest {

  private static final Domain DOMAIN = Inputs.domain(Inputs.scenario("pegs-and-holes", "domain.pddls"));
  private static final Problem PROBLEM = Inputs.problem(Inputs.scenario("pegs-and-holes", "problem.pddls"));
  private static final List<String> INSERTABLE = List.of("(insertable CylindricalPillar_1 CylindricalHole_4)");

  private static String objects() throws Exception {
    return Files.readString(Inputs.example("pegs-and-holes-objects.ttl"));
  }

  private static Resolver commonSenseOnly() {
    return Inputs.resolver(Inputs.kb(Inputs.example("pegs-and-holes.ttl")));
  }

  private static CallContext scene(String turtle) {
    return CallContext.builder().scene("perception", turtle, KnowledgeFormat.TURTLE).build();
  }

  @Test
  void sceneKnowledgeCountsForItsCallOnly() throws Exception {
    Resolver resolver = commonSenseOnly();
    assertEquals(List.of(), added(resolver.resolve(List.of(DOMAIN), PROBLEM, null)), "no sizes, no rule fact");
    Resolution withScene = resolver.resolve(List.of(DOMAIN), PROBLEM, scene(objects()), null);
    assertEquals(INSERTABLE, added(withScene));
    assertEquals(List.of(), added(resolver.resolve(List.of(DOMAIN), PROBLEM, null)), "the scene did not stay");
    // The same facts as a resolver that holds the objects in its knowledge.
    Resolver both = Inputs.resolver(Inputs.kb(Inputs.example("pegs-and-holes.ttl"),
        Inputs.example("pegs-and-holes-objects.ttl")));
    assertEquals(added(both.resolve(List.of(DOMAIN), PROBLEM, null)), added(withScene));
  }

  @Test
  void aSmallerHoleInTheNextSceneEstablishesNothing() throws Exception {
    Resolver resolver = commonSenseOnly();
    String shrunk = objects().replace("<uri:cril/demo2/CylindricalHole_4> a shapes:CylindricalHole ; shapes:size 3.0",
        "<uri:cril/demo2/CylindricalHole_4> a shapes:CylindricalHole ; shapes:size 1.0");
    assertTrue(!shrunk.equals(objects()), "the fixture still has the hole's size 3.0");
    assertEquals(List.of(), added(resolver.resolve(List.of(DOMAIN), PROBLEM, scene(shrunk), null)));
    assertEquals(INSERTABLE, added(resolver.resolve(List.of(DOMAIN), PROBLEM, scene(objects()), null)));
  }

  @Test
  void cancelledBetweenStages() throws Exception {
    Resolver resolver = commonSenseOnly();
    AtomicInteger polls = new AtomicInteger();
    CallContext call = CallContext.builder().scene("perception", objects(), KnowledgeFormat.TURTLE)
        .cancelled(() -> polls.incrementAndGet() > 1).build();
    ResolverException e = assertThrows(ResolverException.class,
        () -> resolver.resolve(List.of(DOMAIN), PROBLEM, call, null));
    assertEquals("resolve-cancelled", e.diagnostics().get(0).code());
    assertTrue(e.getMessage().contains("before reasoning"), e.getMessage());
    assertEquals(INSERTABLE, added(resolver.resolve(List.of(DOMAIN), PROBLEM, scene(objects()), null)),
        "a cancelled call leaves the resolver usable");
  }

  @Test
  void budgetSpentBetweenStages() throws Exception {
    Resolver resolver = commonSenseOnly();
    CallContext call = CallContext.builder().timeout(Duration.ofMillis(1)).cancelled(() -> {
      try {
        Thread.sleep(5);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
      }
      return false;
    }).build();
    ResolverException e = assertThrows(ResolverException.class,
        () -> resolver.resolve(List.of(DOMAIN), PROBLEM, call, null));
    assertEquals("resolve-timeout", e.diagnostics().get(0).code());
  }

  @Test
  void badSceneTextIsAKnowledgeErrorWithItsPosition() {
    var e = assertThrows(org.pddls.reasoning.kb.KnowledgeException.class,
        () -> scene("<uri:a> <uri:b> ."));
    assertTrue(e.getMessage().startsWith("perception:1:"), e.getMessage());
  }

  @Test
  void oneResolverPerThread() throws Exception {
    String big = objects();
    String shrunk = big.replace("shapes:size 3.0", "shapes:size 1.0");
    List<String> expectedBig = INSERTABLE;
    ExecutorService pool = Executors.newFixedThreadPool(3);
    try {
      List<Future<List<List<String>>>> futures = new ArrayList<>();
      for (int t = 0; t < 3; t++) {
        futures.add(pool.submit(() -> {
          Resolver own = commonSenseOnly();
          List<List<String>> seen = new ArrayList<>();
          for (int i = 0; i < 4; i++) {
            seen.add(added(own.resolve(List.of(DOMAIN), PROBLEM, scene(i % 2 == 0 ? big : shrunk), null)));
          }
          return seen;
        }));
      }
      for (Future<List<List<String>>> f : futures) {
        assertEquals(List.of(expectedBig, List.of(), expectedBig, List.of()), f.get());
      }
    } finally {
      pool.shutdownNow();
    }
  }

  /**
   * The call's timeout bounds a long rule itself, not only the steps between stages: the resolver allows a
   * rule a minute, the call a third of a second, and the call ends by its own bound.
   */
  @Test
  void callTimeoutBoundsARunningRule() throws Exception {
    StringBuilder slow = new StringBuilder("""
        @prefix sh: <http://www.w3.org/ns/shacl#> .
        <uri:cril/action/insertable> <uri:pddls#establishedWith> <urn:ex:Slow> .
        <urn:ex:Slow> a sh:NodeShape ; sh:targetNode <uri:cril/demo2/CylindricalPillar_1> ; sh:rule [
          a sh:SPARQLRule ;
          sh:construct "CONSTRUCT { $this <uri:cril/action/insertable> ?z } WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i . ?j ?k ?z }" ] .
        """);
    for (int i = 0; i < 300; i++) {
      slow.append("<urn:ex:n").append(i).append("> <urn:ex:near> <urn:ex:m").append(i).append("> .\n");
    }
    java.nio.file.Path file = Files.createTempFile("slow-rule", ".ttl");
    try {
      Files.writeString(file, slow.toString());
      Resolver resolver = Inputs.resolver(Inputs.kb(Inputs.example("pegs-and-holes.ttl"),
          Inputs.example("pegs-and-holes-objects.ttl"), file));
      CallContext call = CallContext.builder().timeout(Duration.ofMillis(300)).build();
      org.pddls.core.diag.InputException e = org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(
          Duration.ofSeconds(30), () -> assertThrows(org.pddls.core.diag.InputException.class,
              () -> resolver.resolve(List.of(DOMAIN), PROBLEM, call, null)));
      String code = e.diagnostics().get(0).code();
      assertTrue(List.of("cp-timeout", "reasoning-timeout", "resolve-timeout").contains(code), code);
    } finally {
      Files.deleteIfExists(file);
    }
  }
}
