package org.pddls.server.internal;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.resolver.Resolver;
import org.pddls.server.SkillSource;

/**
 * One worker's warm state: its own knowledge base and resolver (HermiT classified once), for one version of
 * the server's knowledge (its files and its skill source's). Confined to the worker thread that built it:
 * HermiT is not thread-safe.
 */
final class Warm {

  private final Resolver resolver;
  private final long version;
  private final boolean hasKnowledge;
  private KnowledgeReasoner asker;

  private Warm(Resolver resolver, long version, boolean hasKnowledge) {
    this.resolver = resolver;
    this.version = version;
    this.hasKnowledge = hasKnowledge;
  }

  /** Reads the knowledge files and the skill source's knowledge, and classifies them. */
  static Warm build(List<Path> knowledge, Optional<SkillSource> skills, long version, ErrorHandler handler) {
    KnowledgeBase.Builder kb = KnowledgeBase.builder().addAll(knowledge);
    skills.ifPresent(s -> s.addKnowledge(kb));
    KnowledgeBase built = kb.build(handler);
    boolean any = !knowledge.isEmpty() || !built.sources().isEmpty();
    return new Warm(Resolver.builder().knowledge(any ? built : KnowledgeBase.empty()).build(handler), version, any);
  }

  /**
   * A reasoner over the same knowledge for {@code /ask}, built on the first question (HermiT prepared once
   * more): the resolver keeps its own reasoner to itself.
   */
  KnowledgeReasoner asker() {
    if (asker == null) {
      asker = KnowledgeReasoner.builder().knowledge(resolver.knowledge()).build(ErrorHandler.silent());
    }
    return asker;
  }

  Resolver resolver() {
    return resolver;
  }

  long version() {
    return version;
  }

  /** True when the server has knowledge of its own (then every request is resolved against it). */
  boolean hasKnowledge() {
    return hasKnowledge;
  }
}
