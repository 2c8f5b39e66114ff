package org.pddls.cli;

import org.pddls.repository.RemoteEndpoint;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;

/** {@code pddls repo init --repo DIR}: an empty embedded repository. */
@Command(name = "init", mixinStandardHelpOptions = true,
    description = {"Create an empty embedded repository (a TDB2 dataset) in DIR; an existing one is left as it is."},
    footerHeading = "%nExample:%n", footer = {"  pddls repo init --repo skills/"})
final class RepoInitCommand extends RepoSubcommand {

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    if (RemoteEndpoint.isEndpoint(repo.location())) {
      reporter.error("--repo", "repo-init-remote", "an endpoint's dataset is created by its store",
          "create the dataset there (Fuseki: --tdb2 --loc DIR /dataset), then pddls repo add");
      return ExitCodes.BAD_INPUT;
    }
    repo.domains();
    err().println("pddls repo init: " + repo.location() + ": " + repo.domains().size() + " domains, "
        + repo.knowledge().size() + " knowledge graphs");
    return ExitCodes.OK;
  }
}
