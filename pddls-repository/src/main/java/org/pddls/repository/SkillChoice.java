package org.pddls.repository;

import java.util.List;

/**
 * Which skills a plan query takes besides the primary domain's: the relevant ones (the default), all of the
 * repository's ({@code --skills all}), or those named by IRI ({@code --skills IRI,IRI}).
 *
 * @param mode {@code relevant}, {@code all} or {@code picked}
 * @param iris the picked skills' IRIs ({@code picked} only)
 */
public record SkillChoice(String mode, List<String> iris) {
  public static final SkillChoice RELEVANT = new SkillChoice("relevant", List.of());
  public static final SkillChoice ALL = new SkillChoice("all", List.of());

  public SkillChoice {
    iris = List.copyOf(iris);
  }

  public static SkillChoice picked(List<String> iris) {
    return new SkillChoice("picked", iris);
  }

  /** {@code all}, or a comma-separated list of IRIs, as {@code --skills} takes it. */
  public static SkillChoice parse(String option) {
    if (option == null || option.isBlank() || option.equals("relevant")) {
      return RELEVANT;
    }
    if (option.equals("all")) {
      return ALL;
    }
    return picked(List.of(option.split("\\s*,\\s*")));
  }
}
