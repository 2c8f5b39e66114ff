package org.pddls.server;

import java.util.List;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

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
}
