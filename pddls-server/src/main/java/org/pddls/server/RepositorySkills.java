package org.pddls.server;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.KnowledgeEntry;
import org.pddls.repository.PlanQuery;
import org.pddls.repository.SkillChoice;
import org.pddls.repository.SkillRepository;

/**
 * A skill repository as the service's source of skills: a {@code /plan} request without {@code domains} is a
 * plan query, the problem's {@code (:domain ...)} the primary domain and the skills relevant to its goal (or
 * those the request names) joined to it, exactly as {@code pddls plan --repo} selects them. Thread-safe: the
 * repository's reads are (TDB2 read transactions, or HTTP requests to an endpoint).
 */
public final class RepositorySkills implements SkillSource {

  private final SkillRepository repository;

  public RepositorySkills(SkillRepository repository) {
    this.repository = Objects.requireNonNull(repository, "repository");
  }

  /**
   * Writes the repository's knowledge graphs into {@code folder}, one N-Triples file each, for the server's
   * warm knowledge ({@link ServerSettings.Builder#knowledge}): the knowledge a plan query resolves with, as
   * {@code pddls plan --repo} does. The domains stay in the repository.
   *
   * @return the files written, in the repository's order
   */
  public List<Path> writeKnowledge(Path folder) throws IOException {
    Files.createDirectories(folder);
    List<Path> written = new ArrayList<>();
    List<KnowledgeEntry> entries = repository.knowledge();
    for (int i = 0; i < entries.size(); i++) {
      Path file = folder.resolve("knowledge-" + (i + 1) + ".nt");
      try (OutputStream out = Files.newOutputStream(file)) {
        RDFDataMgr.write(out, repository.knowledgeGraph(entries.get(i)), Lang.NTRIPLES);
      }
      written.add(file);
    }
    return written;
  }

  @Override
  public List<Domain> domainsFor(Problem problem, List<String> skills, ErrorHandler handler) {
    SkillChoice choice = skills.isEmpty() ? SkillChoice.RELEVANT : SkillChoice.picked(skills);
    return PlanQuery.builder(repository).problem(problem).skills(choice).build().selectedDomains(handler);
  }

  /** The catalog's domain versions and knowledge graphs: any add or remove changes it. */
  @Override
  public long version() {
    long h = 17;
    for (DomainEntry d : repository.domains()) {
      h = 31 * h + (d.graph() + ' ' + d.version() + ' ' + d.sha256()).hashCode();
    }
    for (KnowledgeEntry k : repository.knowledge()) {
      h = 31 * h + (k.graph() + ' ' + k.sha256()).hashCode();
    }
    return h;
  }
}
