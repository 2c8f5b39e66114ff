package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.SelectedSkill;
import org.pddls.repository.SkillSelection;

/**
 * Relevance lifted to IRIs, before grounding: from the goal's predicate IRIs, closed by the knowledge
 * ({@link KnowledgeClosure}); a skill that adds a needed predicate is relevant, and its preconditions are
 * needed in turn; to a fixpoint. A relevant skill with a parameter type no object of the problem or the
 * knowledge (nor a constant of its domain) can fill is dropped. Each round asks the {@link CatalogSnapshot}
 * for the new predicates: one query to the store with them as a {@code VALUES} block the first time, nothing
 * once the snapshot knows them; the catalog is never read whole.
 */
public final class Selector {

  private final CatalogSnapshot catalog;
  private final KnowledgeClosure knowledge;
  private final Map<String, DomainEntry> domainsByGraph;

  public Selector(CatalogSnapshot catalog, Graph knowledgeGraph, List<DomainEntry> domains) {
    this.catalog = catalog;
    this.knowledge = new KnowledgeClosure(knowledgeGraph);
    this.domainsByGraph = new HashMap<>();
    domains.forEach(d -> domainsByGraph.put(d.graph(), d));
  }

  private record Candidate(String entry, String iri, String name, String graph, String addedNeed) {}

  /**
   * @param primary the primary domain (taken whole)
   * @param goalPredicates the goal's predicate IRIs
   * @param objectTypes the type IRIs of the problem's objects
   */
  public SkillSelection relevant(DomainEntry primary, Set<String> goalPredicates, Set<String> objectTypes) {
    CatalogSnapshot.DomainFacts facts = catalog.facts();
    Graph subtypes = facts.subtypes();
    Map<String, Set<String>> constantTypes = facts.constantTypes();
    Set<String> available = new HashSet<>(objectTypes);
    available.addAll(knowledge.assertedClasses());
    available.addAll(constantTypes.getOrDefault(primary.graph(), Set.of()));
    Set<String> fillable = knowledge.supertypes(available, subtypes);

    Set<String> needed = knowledge.needed(goalPredicates);
    Set<String> frontier = new LinkedHashSet<>(needed);
    Map<String, Candidate> selected = new LinkedHashMap<>();
    Set<String> rejected = new HashSet<>();
    List<String> dropped = new ArrayList<>();
    while (!frontier.isEmpty()) {
      List<Candidate> fresh = new ArrayList<>();
      Set<String> seen = new HashSet<>();
      for (List<CatalogSnapshot.Adder> adders : catalog.adders(frontier).values()) {
        for (CatalogSnapshot.Adder a : adders) {
          if (!selected.containsKey(a.entry()) && !rejected.contains(a.entry()) && seen.add(a.entry())) {
            fresh.add(new Candidate(a.entry(), a.iri(), a.name(), a.graph(), a.predicate()));
          }
        }
      }
      frontier = new LinkedHashSet<>();
      if (fresh.isEmpty()) {
        break;
      }
      Map<String, CatalogSnapshot.Details> details = catalog.details(fresh.stream().map(Candidate::entry).toList());
      for (Candidate c : fresh) {
        Set<String> own = knowledge.supertypes(constantTypes.getOrDefault(c.graph(), Set.of()), subtypes);
        boolean fills = details.get(c.entry()).types().stream()
            .allMatch(t -> fillable.contains(t) || own.contains(t));
        if (!fills) {
          rejected.add(c.entry());
          dropped.add(c.iri());
          continue;
        }
        selected.put(c.entry(), c);
        Set<String> more = knowledge.needed(details.get(c.entry()).requires());
        for (String p : more) {
          if (needed.add(p)) {
            frontier.add(p);
          }
        }
      }
    }
    List<SelectedSkill> out = new ArrayList<>(primarySkills(primary, "primary-domain"));
    Set<String> taken = new HashSet<>();
    out.forEach(s -> taken.add(s.iri() + " " + s.domain()));
    for (Candidate c : selected.values()) {
      DomainEntry d = domainsByGraph.get(c.graph());
      if (d != null && taken.add(c.iri() + " " + d.name())) {
        out.add(new SelectedSkill(c.iri(), c.name(), d.name(), d.publisher(), d.version(), c.addedNeed(), "relevant"));
      }
    }
    return new SkillSelection(primary, "relevant", out, catalog.skillCount(), needed, dropped);
  }

  /** Every skill of the repository ({@code --skills all}). */
  public SkillSelection all(DomainEntry primary) {
    List<SelectedSkill> out = new ArrayList<>(primarySkills(primary, "primary-domain"));
    for (DomainEntry d : domainsByGraph.values().stream()
        .sorted(java.util.Comparator.comparing(DomainEntry::name)).toList()) {
      if (!d.graph().equals(primary.graph())) {
        out.addAll(primarySkills(d, "all"));
      }
    }
    return new SkillSelection(primary, "all", out, catalog.skillCount(), Set.of(), List.of());
  }

  /** The primary domain's skills and those picked by IRI ({@code --skills IRI,IRI}); unknown IRIs are errors. */
  public SkillSelection picked(DomainEntry primary, List<String> iris, List<String> unknown) {
    List<SelectedSkill> out = new ArrayList<>(primarySkills(primary, "primary-domain"));
    Set<String> found = new HashSet<>();
    for (DomainEntry d : domainsByGraph.values()) {
      if (d.graph().equals(primary.graph())) {
        continue;
      }
      for (SelectedSkill s : primarySkills(d, "picked")) {
        if (iris.contains(s.iri())) {
          out.add(s);
          found.add(s.iri());
        }
      }
    }
    for (SelectedSkill s : out) {
      found.add(s.iri());
    }
    iris.stream().filter(i -> !found.contains(i)).forEach(unknown::add);
    return new SkillSelection(primary, "picked", out, catalog.skillCount(), Set.of(), List.of());
  }

  private List<SelectedSkill> primarySkills(DomainEntry d, String reason) {
    List<SelectedSkill> out = new ArrayList<>();
    for (CatalogSnapshot.Skill s : catalog.skillsOf(d.graph())) {
      out.add(new SelectedSkill(s.iri(), s.name(), d.name(), d.publisher(), d.version(), null, reason));
    }
    return out;
  }
}
