package org.pddls.repository;

/**
 * Which skills {@link SkillRepository#skills} lists: null fields match everything.
 *
 * @param adds only skills that add this predicate IRI
 * @param publisher only skills of this publisher's IRI
 */
public record SkillFilter(String adds, String publisher) {
  public static final SkillFilter ALL = new SkillFilter(null, null);

  public boolean matches(SkillEntry s) {
    return (adds == null || s.adds().contains(adds)) && (publisher == null || publisher.equals(s.publisher()));
  }
}
