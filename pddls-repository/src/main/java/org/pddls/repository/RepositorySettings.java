package org.pddls.repository;

import java.util.Objects;
import org.pddls.jena.context.ContextSettings;
import org.pddls.reasoning.kb.KnowledgeSettings;
import org.pddls.reasoning.owl.ReasonerSettings;

/**
 * How a repository reads what is added to it. Defaults: no remote contexts ({@link ContextSettings#DEFAULT}),
 * imports from a local catalog only ({@link KnowledgeSettings#DEFAULT}), HermiT's defaults for the
 * consistency check of added knowledge.
 *
 * @param contexts how domains' {@code :context} references load
 * @param knowledge how knowledge files and their imports load
 * @param reasoner HermiT's settings for the consistency check
 */
public record RepositorySettings(ContextSettings contexts, KnowledgeSettings knowledge, ReasonerSettings reasoner) {

  public static final RepositorySettings DEFAULT =
      new RepositorySettings(ContextSettings.DEFAULT, KnowledgeSettings.DEFAULT, ReasonerSettings.DEFAULT);

  public RepositorySettings {
    Objects.requireNonNull(contexts, "contexts");
    Objects.requireNonNull(knowledge, "knowledge");
    Objects.requireNonNull(reasoner, "reasoner");
  }
}
