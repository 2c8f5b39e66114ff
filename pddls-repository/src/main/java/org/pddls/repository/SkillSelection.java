package org.pddls.repository;

import java.util.List;
import java.util.Set;

/**
 * Which skills of the repository a plan query took and why.
 *
 * @param primaryDomain the domain the problem's {@code :domain} names (taken whole; the output's name)
 * @param mode {@code relevant} (lifted relevance), {@code all} ({@code --skills all}) or {@code picked}
 * @param selected the skills taken, primary domain's first
 * @param considered the skills in the repository
 * @param neededPredicates the predicate IRIs the goal needs, closed as the relevance analysis closes them
 * @param dropped skills that add a needed predicate but whose parameter types no object can fill
 */
public record SkillSelection(DomainEntry primaryDomain, String mode, List<SelectedSkill> selected, int considered,
    Set<String> neededPredicates, List<String> dropped) {
  public SkillSelection {
    selected = List.copyOf(selected);
    neededPredicates = Set.copyOf(neededPredicates);
    dropped = List.copyOf(dropped);
  }

  /** Skills considered and not selected. */
  public int notSelected() {
    return Math.max(0, considered - selected.size());
  }
}
