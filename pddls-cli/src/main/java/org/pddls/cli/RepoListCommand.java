package org.pddls.cli;

import jakarta.json.JsonWriter;
import jakarta.json.stream.JsonGenerator;
import java.util.List;
import java.util.Map;
import org.pddls.jena.json.Jsons;
import org.pddls.repository.KnowledgeEntry;
import org.pddls.repository.RepositoryListing;
import org.pddls.repository.SkillEntry;
import org.pddls.repository.SkillFilter;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code pddls repo list --repo R [--format text|json] [--adds IRI] [--publisher IRI]}. */
@Command(name = "list", mixinStandardHelpOptions = true,
    description = {"List the skills (IRI, name, domain, publisher, version, parameter types) and the knowledge graphs."},
    footerHeading = "%nExample:%n",
    footer = {"  pddls repo list --repo skills/ --adds http://example.org/cell#holding --format json"})
final class RepoListCommand extends RepoSubcommand {

  @Option(names = "--format", paramLabel = "FORMAT", defaultValue = "text", description = "text or json (default: ${DEFAULT-VALUE}).")
  String format;

  @Option(names = "--adds", paramLabel = "IRI", description = "Only skills that add this predicate IRI.")
  String adds;

  @Option(names = "--publisher", paramLabel = "IRI", description = "Only this publisher's skills.")
  String publisher;

  @Override
  protected int run(SkillRepository repo, Reporter reporter) {
    if (!format.equals("text") && !format.equals("json")) {
      reporter.error("--format", "bad-format", "unknown format '" + format + "'", "use text or json");
      return ExitCodes.BAD_INPUT;
    }
    List<SkillEntry> skills = repo.skills(new SkillFilter(adds, publisher));
    List<KnowledgeEntry> knowledge = repo.knowledge();
    if (format.equals("json")) {
      try (JsonWriter w = Jsons.PROVIDER.createWriterFactory(Map.of(JsonGenerator.PRETTY_PRINTING, true)).createWriter(out())) {
        w.writeObject(RepositoryListing.json(skills, knowledge));
      }
      out().println();
      return ExitCodes.OK;
    }
    for (SkillEntry k : skills) {
      out().println(k.iri() + "  " + k.name() + "  domain " + k.domain() + "  publisher " + k.publisher()
          + "  v" + k.version() + "  (" + String.join(" ", k.parameterTypes().stream()
              .map(t -> t.isEmpty() ? "object" : t).toList()) + ")");
    }
    for (KnowledgeEntry k : knowledge) {
      out().println("knowledge " + k.graph() + "  " + k.fileName() + "  publisher " + k.publisher() + "  "
          + k.triples() + " triples");
    }
    err().println("pddls repo list: " + skills.size() + " skill" + (skills.size() == 1 ? "" : "s") + ", "
        + knowledge.size() + " knowledge graph" + (knowledge.size() == 1 ? "" : "s"));
    return ExitCodes.OK;
  }
}
