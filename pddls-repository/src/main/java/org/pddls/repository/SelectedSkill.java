package org.pddls.repository;

/**
 * One skill a plan query took.
 *
 * @param iri the skill's IRI
 * @param name the action's name in its domain
 * @param domain its domain's name
 * @param publisher its publisher's IRI
 * @param version its domain's version
 * @param neededPredicate the needed predicate IRI it adds that selected it; null when it came with the primary
 *     domain or was picked by hand
 * @param reason {@code relevant}, {@code primary-domain}, {@code picked} or {@code all}
 */
public record SelectedSkill(String iri, String name, String domain, String publisher, int version,
    String neededPredicate, String reason) {}
