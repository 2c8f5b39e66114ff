package org.pddls.repository;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Action;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypedName;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.repository.internal.CatalogSnapshot;
import org.pddls.repository.internal.DomainAnalysis;
import org.pddls.repository.internal.KnowledgeClosure;
import org.pddls.repository.internal.Selector;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;
import org.pddls.resolver.ResolverSettings;

/**
 * A PDDLS problem answered as a plan query over a skill repository: the domain its {@code (:domain NAME)}
 * names is the primary domain (taken whole, and the output's name); the other skills relevant to the goal
 * (or all of them, or those picked by IRI: {@link SkillChoice}) join it; the repository's knowledge graphs,
 * and any further knowledge files, are the knowledge. The selected skills are merged exactly as the resolver
 * merges several domains.
 *
 * <pre>{@code
 * PlanQueryResult r = PlanQuery.builder(repo).problem(problem).knowledgeFiles(List.of(extra)).build().run(handler);
 * r.resolution().domain();       // plain PDDL over the selected skills
 * r.selection().selected();      // each skill with its IRI, publisher, version and the need that selected it
 * }</pre>
 */
public final class PlanQuery {

  private final SkillRepository repository;
  private final Problem problem;
  private final List<Path> knowledgeFiles;
  private final ResolverSettings settings;
  private final SkillChoice choice;

  private PlanQuery(Builder b) {
    this.repository = b.repository;
    this.problem = Objects.requireNonNull(b.problem, "problem");
    this.knowledgeFiles = List.copyOf(b.knowledgeFiles);
    this.settings = b.settings;
    this.choice = b.choice;
  }

  public static Builder builder(SkillRepository repository) {
    return new Builder(repository);
  }

  /** The selection alone, without resolving: what {@link #run} would merge. */
  public SkillSelection select(ErrorHandler handler) {
    return select(handler, repository.snapshot());
  }

  private SkillSelection select(ErrorHandler handler, CatalogSnapshot catalog) {
    String source = problem.span().file() == null ? problem.name() : problem.span().file();
    DomainEntry primaryEntry = repository.primaryDomain(catalog, problem.domain(), source);
    List<DomainEntry> domains = catalog.domains();
    Graph knowledge = catalog.knowledgeUnion();
    if (!knowledgeFiles.isEmpty()) {
      KnowledgeBase extra = KnowledgeBase.builder().settings(repository.knowledgeSettings())
          .addAll(knowledgeFiles).build(handler);
      Graph both = org.apache.jena.sparql.graph.GraphFactory.createDefaultGraph();
      knowledge.find().forEachRemaining(both::add);
      extra.graph().find().forEachRemaining(both::add);
      knowledge = both;
    }
    Selector selector = new Selector(catalog, knowledge, domains);
    return switch (choice.mode()) {
      case "all" -> selector.all(primaryEntry);
      case "picked" -> {
        List<String> unknown = new ArrayList<>();
        SkillSelection s = selector.picked(primaryEntry, choice.iris(), unknown);
        if (!unknown.isEmpty()) {
          throw new RepositoryException("--skills", "repo-unknown-skill",
              "no skill of the repository has the IRI " + String.join(", ", unknown), "see pddls repo list");
        }
        yield s;
      }
      default -> {
        Domain primary = repository.domain(primaryEntry, handler);
        LinkedNames names = repository.contexts().resolve(problem, primary, handler);
        Set<String> goal = new HashSet<>();
        DomainAnalysis.predicates(problem.goal(), names, primary.name(), goal);
        KnowledgeClosure closure = new KnowledgeClosure(knowledge);
        Set<String> types = new HashSet<>();
        for (TypedName o : problem.objects()) {
          if (o.type() != null) {
            o.type().names().forEach(t -> types.add(DomainAnalysis.typeIri(names, primary.name(), t)));
          }
          names.iriOf(SymbolKind.OBJECT, o.name()).ifPresent(iri -> types.addAll(closure.classesOf(iri)));
        }
        types.remove("");
        yield selector.relevant(primaryEntry, goal, types);
      }
    };
  }

  /**
   * Selects, then resolves the problem over the selected skills and the knowledge.
   *
   * @throws RepositoryException for an unknown primary domain or picked skill, or a store failure
   * @throws org.pddls.core.diag.InputException for bad knowledge, conflicting skills, contradicted facts
   */
  public PlanQueryResult run(ErrorHandler handler) {
    CatalogSnapshot catalog = repository.snapshot();
    KnowledgeBase.Builder kb = KnowledgeBase.builder().settings(repository.knowledgeSettings());
    for (CatalogSnapshot.Knowledge k : catalog.knowledge()) {
      kb.add(k.entry().fileName(), k.nTriples(), KnowledgeFormat.N_TRIPLES, null);
    }
    kb.addAll(knowledgeFiles);
    SkillSelection selection = select(handler, catalog);
    List<Domain> domains = domainsOf(catalog, selection, handler);
    Resolver resolver = Resolver.builder().knowledge(kb.build(handler)).settings(settings).build(handler);
    Resolution resolution = resolver.resolve(domains, problem, handler);
    return new PlanQueryResult(resolution, selection);
  }

  /**
   * The domains of the selected skills, the primary domain first and whole, every other one with its selected
   * actions only: what {@link #run} resolves, for callers that resolve with knowledge of their own (a planning
   * service keeps its resolvers warm).
   *
   * @throws RepositoryException for an unknown primary domain or picked skill, or a store failure
   */
  public List<Domain> selectedDomains(ErrorHandler handler) {
    CatalogSnapshot catalog = repository.snapshot();
    return domainsOf(catalog, select(handler, catalog), handler);
  }

  private List<Domain> domainsOf(CatalogSnapshot catalog, SkillSelection selection, ErrorHandler handler) {
    Map<String, Set<String>> byDomain = new LinkedHashMap<>();
    for (SelectedSkill s : selection.selected()) {
      byDomain.computeIfAbsent(s.domain() + " " + s.publisher(), k -> new HashSet<>()).add(s.name());
    }
    List<Domain> domains = new ArrayList<>();
    for (DomainEntry d : catalog.domains()) {
      Set<String> actions = byDomain.get(d.name() + " " + d.publisher());
      if (actions == null) {
        continue;
      }
      Domain domain = repository.domain(d, handler);
      if (d.graph().equals(selection.primaryDomain().graph())) {
        domains.add(0, domain);
      } else {
        domains.add(domain.toBuilder().structures(domain.structures().stream()
            .filter(x -> !(x instanceof Action) || actions.contains(x.name())).toList()).build());
      }
    }
    if (domains.isEmpty()) {
      handler.report(Diagnostic.error(SourceSpan.NONE, "repo-empty-selection", "no skill was selected", ""));
    }
    return domains;
  }

  /** Builds a {@link PlanQuery}. */
  public static final class Builder {
    private final SkillRepository repository;
    private Problem problem;
    private final List<Path> knowledgeFiles = new ArrayList<>();
    private ResolverSettings settings = ResolverSettings.DEFAULT;
    private SkillChoice choice = SkillChoice.RELEVANT;

    private Builder(SkillRepository repository) {
      this.repository = Objects.requireNonNull(repository, "repository");
    }

    public Builder problem(Problem value) {
      this.problem = value;
      return this;
    }

    /** Knowledge beyond the repository's ({@code --kb}). */
    public Builder knowledgeFiles(List<Path> files) {
      knowledgeFiles.addAll(files);
      return this;
    }

    public Builder settings(ResolverSettings value) {
      this.settings = Objects.requireNonNull(value, "settings");
      return this;
    }

    public Builder skills(SkillChoice value) {
      this.choice = Objects.requireNonNull(value, "skills");
      return this;
    }

    public PlanQuery build() {
      return new PlanQuery(this);
    }
  }
}
