package org.pddls.server;

import java.util.List;
import java.util.Optional;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.repository.SkillRepository;

/**
 * Where a {@code /plan} request without {@code domains} finds its skills: a skill repository. Optional: a
 * server without one plans only requests that carry their domains. Implementations must be thread-safe
 * (every worker asks).
 */
public interface SkillSource {

  /**
   * The domains that plan {@code problem}.
   *
   * @param skills the skill IRIs the request names; empty for the skills relevant to the problem
   * @throws org.pddls.core.diag.InputException when no skill fits (its diagnostics go back as data)
   */
  List<Domain> domainsFor(Problem problem, List<String> skills, ErrorHandler handler);

  /** Changes whenever the content changes: workers rebuild their warm state when it does. */
  long version();

  /**
   * Adds the source's knowledge to a worker's warm knowledge, which is rebuilt whenever {@link #version}
   * changes. None by default.
   */
  default void addKnowledge(KnowledgeBase.Builder knowledge) {}

  /**
   * The repository behind the source, for the service's repository endpoints ({@code GET /skills}, {@code
   * POST/DELETE /domains}, {@code /repo/sparql}); empty when it has none.
   */
  default Optional<SkillRepository> repository() {
    return Optional.empty();
  }
}
