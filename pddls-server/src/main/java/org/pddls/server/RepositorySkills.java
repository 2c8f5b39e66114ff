package org.pddls.server;

import java.io.StringWriter;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.KnowledgeEntry;
import org.pddls.repository.PlanQuery;
import org.pddls.repository.SkillChoice;
import org.pddls.repository.SkillRepository;

/**
 * A skill repository as the service's source of skills: a {@code /plan} request without {@code domains} is a
 * plan query, the problem's {@code (:domain ...)} the primary domain and the skills relevant to its goal (or
 * those the request names) joined to it, exactly as {@code pddls plan --repo} selects them; its knowledge
 * graphs are part of every worker's warm knowledge. Thread-safe: the
 * repository's reads are (TDB2 read transactions, or HTTP requests to an endpoint).
 */
public final class RepositorySkills implements SkillSource {

  private final SkillRepository repository;

  public RepositorySkills(SkillRepository repository) {
    this.repository = Objects.requireNonNull(repository, "repository");
  }

  /** The repository's knowledge graphs, each under its file name: what a plan query resolves with. */
  @Override
  public void addKnowledge(KnowledgeBase.Builder knowledge) {
    for (KnowledgeEntry entry : repository.knowledge()) {
      StringWriter text = new StringWriter();
      RDFDataMgr.write(text, repository.knowledgeGraph(entry), Lang.NTRIPLES);
      knowledge.add(entry.fileName(), text.toString(), KnowledgeFormat.N_TRIPLES, null);
    }
  }

  @Override
  public Optional<SkillRepository> repository() {
    return Optional.of(repository);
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
