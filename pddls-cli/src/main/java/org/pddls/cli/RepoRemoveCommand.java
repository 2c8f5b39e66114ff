package org.pddls.cli;

import java.util.List;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code pddls repo remove --repo R DOMAIN-NAME|IRI}. */
@Command(name = "remove", mixinStandardHelpOptions = true,
    description = {"Remove a domain (by name, IRI or graph IRI) with its skills, or a knowledge graph (by file"
        + " name or graph IRI), in one transaction."},
    footerHeading = "%nExample:%n", footer = {"  pddls repo remove --repo skills/ painting-cell"})
final class RepoRemoveCommand extends RepoSubcommand {

  @Parameters(paramLabel = "DOMAIN-NAME|IRI", description = "What to remove.")
  String target;

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    List<String> removed = repo.remove(target);
    if (removed.isEmpty()) {
      reporter.error(target, "repo-nothing-removed", "no domain or knowledge graph of the repository has this name or IRI",
          "see pddls repo list");
      return ExitCodes.BAD_INPUT;
    }
    removed.forEach(r -> err().println("pddls repo remove: removed " + r));
    return ExitCodes.OK;
  }
}
