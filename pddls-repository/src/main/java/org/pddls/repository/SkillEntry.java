package org.pddls.repository;

import java.util.List;

/**
 * One skill (action) of the repository's catalog.
 *
 * @param iri the skill's IRI (the one its domain's {@code :context} binds the action to, else one the
 *     repository gives it under {@code urn:pddls:repository:})
 * @param name the action's name in its domain
 * @param domain the domain's name
 * @param publisher the publisher's IRI
 * @param version the domain's version in this repository (1, then one more at each replacement)
 * @param parameterTypes the IRIs of its parameters' types, in parameter order ({@code object}: empty string)
 * @param requires the predicate IRIs its precondition mentions
 * @param adds the predicate IRIs it adds
 * @param deletes the predicate IRIs it deletes
 * @param requirements the PDDL requirements of its domain
 */
public record SkillEntry(String iri, String name, String domain, String publisher, int version,
    List<String> parameterTypes, List<String> requires, List<String> adds, List<String> deletes,
    List<String> requirements) {
  public SkillEntry {
    parameterTypes = List.copyOf(parameterTypes);
    requires = List.copyOf(requires);
    adds = List.copyOf(adds);
    deletes = List.copyOf(deletes);
    requirements = List.copyOf(requirements);
  }
}
