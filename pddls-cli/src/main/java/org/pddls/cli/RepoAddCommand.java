package org.pddls.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.pddls.repository.AddResult;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code pddls repo add --repo R [--publisher IRI] FILE...}. */
@Command(name = "add", mixinStandardHelpOptions = true,
    description = {
      "Add domains (.pddls, .pddl, PDDL-JSON .json, PDDL-JSON-LD .jsonld) and knowledge (Turtle, N-Triples,"
          + " RDF/XML, JSON-LD, OWL functional, Manchester, OWL/XML) in one transaction.",
      "Every file is checked first (domains parsed, checked, contexts resolved; knowledge parsed and, with the"
          + " repository's, proved consistent): one bad file and nothing is written (exit 2).",
      "A domain with the same name and publisher replaces the one there (version + 1); identical content is"
          + " left as it is."
    },
    footerHeading = "%nExample:%n",
    footer = {"  pddls repo add --repo skills/ --publisher https://arm-co.example/ arm-domain.pddls alignment.ttl"})
final class RepoAddCommand extends RepoSubcommand {

  @Option(names = "--publisher", paramLabel = "IRI",
      description = "The publisher (dcterms:publisher); default: the namespace of the domain's IRI in its context.")
  String publisher;

  @Parameters(paramLabel = "FILE", arity = "1..*", description = "Domains and knowledge files.")
  List<Path> files = new ArrayList<>();

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    if (publisher != null && !publisher.matches("[A-Za-z][A-Za-z0-9+.-]*:\\S+")) {
      reporter.error("--publisher", "bad-publisher", "not an absolute IRI: " + publisher, "give e.g. https://vendor.example/");
      return ExitCodes.BAD_INPUT;
    }
    AddResult r = repo.add(files, publisher, reporter);
    err().printf("pddls repo add: %d domain%s added, %d replaced, %d unchanged, %d knowledge file%s; %d triples written%n",
        r.added().size(), r.added().size() == 1 ? "" : "s", r.replaced().size(), r.unchanged().size(),
        r.knowledge().size(), r.knowledge().size() == 1 ? "" : "s", r.triples());
    r.replaced().forEach(d -> err().println("  " + d.name() + " (" + d.publisher() + ") now version " + d.version()));
    return ExitCodes.OK;
  }
}
