package org.pddls.cli;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/** {@code pddls repo}: a skill repository of vendors' PDDLS domains and knowledge, stored as Linked Data. */
@Command(
    name = "repo",
    mixinStandardHelpOptions = true,
    description = {
      "A skill repository: vendors' PDDLS domains (one named graph per domain version, with its text) and"
          + " knowledge (each file in a named graph), with a catalog of skills by IRI, in an RDF store: an"
          + " embedded TDB2 folder (--repo DIR) or a SPARQL 1.1 endpoint (--repo http(s)://host/dataset).",
      "Problems are answered as plan queries over it: pddls resolve --repo R --problem P, pddls plan --repo R"
          + " --problem P.",
      "Exit status: 0 done, 2 bad input, an unreachable or busy repository, or nothing matched; 1 internal error."
    },
    subcommands = {
      RepoInitCommand.class, RepoAddCommand.class, RepoListCommand.class, RepoShowCommand.class,
      RepoRemoveCommand.class, RepoQueryCommand.class, RepoExportCommand.class
    },
    footerHeading = "%nExamples:%n",
    footer = {
      "  pddls repo init --repo skills/",
      "  pddls repo add --repo skills/ arm-domain.pddls peg-tool-domain.pddls alignment.ttl",
      "  pddls repo list --repo skills/ --adds http://example.org/cell#holding",
      "  pddls plan --repo skills/ --problem problem.pddls"
    })
final class RepoCommand implements Runnable {

  @Spec CommandSpec spec;

  @Override
  public void run() {
    throw new ParameterException(spec.commandLine(), "no repo command given (init, add, list, show, remove, query, export)");
  }
}
