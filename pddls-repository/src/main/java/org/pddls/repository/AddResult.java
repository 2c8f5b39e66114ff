package org.pddls.repository;

import java.util.List;

/**
 * What one {@link SkillRepository#add} did, all in one transaction.
 *
 * @param added domains new to the repository
 * @param replaced domains whose name and publisher were there with other content (version bumped)
 * @param unchanged domains and knowledge files already there with the same content (no-op)
 * @param knowledge knowledge files added or replaced
 * @param triples the triples written
 */
public record AddResult(List<DomainEntry> added, List<DomainEntry> replaced, List<String> unchanged,
    List<KnowledgeEntry> knowledge, long triples) {
  public AddResult {
    added = List.copyOf(added);
    replaced = List.copyOf(replaced);
    unchanged = List.copyOf(unchanged);
    knowledge = List.copyOf(knowledge);
  }
}
