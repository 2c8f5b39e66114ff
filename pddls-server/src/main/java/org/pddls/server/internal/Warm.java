package org.pddls.server.internal;

import java.nio.file.Path;
import java.util.List;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.resolver.Resolver;

/**
 * One worker's warm state: its own knowledge base and resolver (HermiT classified once), for one version of
 * the server's knowledge. Confined to the worker thread that built it: HermiT is not thread-safe.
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

  /** Reads the knowledge files and classifies them. */
  static Warm build(List<Path> knowledge, long version, ErrorHandler handler) {
    KnowledgeBase kb = knowledge.isEmpty() ? KnowledgeBase.empty()
        : KnowledgeBase.builder().addAll(knowledge).build(handler);
    return new Warm(Resolver.builder().knowledge(kb).build(handler), version, !knowledge.isEmpty());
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
