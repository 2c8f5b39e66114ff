package org.pddls.cli;

import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Mixin;

/** What every {@code pddls repo} subcommand shares: the repository's options, opened and closed around the work. */
abstract class RepoSubcommand extends CliCommand {

  @Mixin RepositoryOptions repository = new RepositoryOptions();

  @Override
  protected final int run(Reporter reporter) {
    if (!repository.given()) {
      reporter.error("--repo", "repo-missing", "no repository given", "give --repo DIR or --repo http(s)://host/dataset");
      return ExitCodes.BAD_INPUT;
    }
    try (SkillRepository repo = repository.open()) {
      return run(repo, reporter);
    }
  }

  protected abstract int run(SkillRepository repo, Reporter reporter);
}
