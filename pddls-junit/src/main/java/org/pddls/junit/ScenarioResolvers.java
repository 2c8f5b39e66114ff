package org.pddls.junit;

import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.resolver.Resolver;

/**
 * Resolvers kept per knowledge set, so that a class of a hundred scenarios over the same knowledge
 * classifies it once. {@link PddlsExtension} keeps one for each test class and makes it the one {@link
 * PddlsAssertions} use on the test's thread; it can also be injected as a test parameter. Thread-safe: a
 * resolver (not thread-safe itself) is used by one call at a time.
 */
public final class ScenarioResolvers {

  private static final ThreadLocal<ScenarioResolvers> CURRENT = new ThreadLocal<>();

  private final Map<List<Scenario.Source>, Resolver> byKnowledge = new ConcurrentHashMap<>();

  /** The resolver for {@code knowledge}, built on first use. */
  Resolver resolverFor(List<Scenario.Source> knowledge) {
    return byKnowledge.computeIfAbsent(List.copyOf(knowledge), ScenarioResolvers::build);
  }

  /** How many resolvers (distinct knowledge sets) were built. */
  public int built() {
    return byKnowledge.size();
  }

  static Resolver build(List<Scenario.Source> knowledge) {
    KnowledgeBase.Builder kb = KnowledgeBase.builder();
    for (Scenario.Source s : knowledge) {
      if (s.file() != null) {
        kb.add(s.file());
      } else {
        kb.add(s.name(), s.text(), null, null);
      }
    }
    return Resolver.builder().knowledge(kb.build(ErrorHandler.silent())).build(ErrorHandler.silent());
  }

  /** The resolvers of the running test class's extension on this thread, or null. */
  static ScenarioResolvers current() {
    return CURRENT.get();
  }

  static void setCurrent(ScenarioResolvers value) {
    if (value == null) {
      CURRENT.remove();
    } else {
      CURRENT.set(value);
    }
  }
}
