package org.pddls.cli;

import java.util.Optional;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code pddls repo show --repo R IRI}: a skill or a domain as PDDLS. */
@Command(name = "show", mixinStandardHelpOptions = true,
    description = {"Print a domain (by name, IRI or graph IRI) exactly as added, or a skill (by IRI) as its"
        + " domain with that action alone, as PDDLS."},
    footerHeading = "%nExample:%n", footer = {"  pddls repo show --repo skills/ http://arm-co.example/skills#pick"})
final class RepoShowCommand extends RepoSubcommand {

  @Parameters(paramLabel = "IRI", description = "A skill's IRI, or a domain's name or IRI.")
  String iri;

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    Optional<String> text = repo.show(iri, reporter);
    if (text.isEmpty()) {
      reporter.error(iri, "repo-no-such-skill", "no skill or domain of the repository has this IRI or name",
          "see pddls repo list");
      return ExitCodes.BAD_INPUT;
    }
    out().print(text.get());
    return ExitCodes.OK;
  }
}
