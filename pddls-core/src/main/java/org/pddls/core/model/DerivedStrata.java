package org.pddls.core.model;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The strata of a domain's derived predicates, PDDL 2.2's stratified semantics: a predicate's stratum is
 * at least that of every derived predicate its rules use, and above that of every one they use negated
 * (under {@code not}, or in the antecedent of {@code imply}), so that a rule reads a negated derived
 * predicate only once it is complete. Each predicate gets the least such stratum. A domain where a
 * predicate depends on its own negation (through any chain of rules) has no strata: {@link #offender()}
 * names the first rule found raising a predicate past every possible stratum.
 *
 * <p>Predicates are given and compared as {@link PddlNames#key keys}. Immutable.
 */
public final class DerivedStrata {

  private final List<List<DerivedPredicate>> strata;
  private final Map<String, Integer> stratumOf;
  private final DerivedPredicate offender;

  private DerivedStrata(List<List<DerivedPredicate>> strata, Map<String, Integer> stratumOf,
      DerivedPredicate offender) {
    this.strata = strata;
    this.stratumOf = stratumOf;
    this.offender = offender;
  }

  public static DerivedStrata of(Domain domain) {
    List<DerivedPredicate> rules = new ArrayList<>();
    for (Structure s : domain.structures()) {
      if (s instanceof DerivedPredicate d) {
        rules.add(d);
      }
    }
    return of(rules);
  }

  /** The strata of these rules, in the order given within each stratum. */
  public static DerivedStrata of(List<DerivedPredicate> rules) {
    Map<String, Integer> level = new LinkedHashMap<>();
    rules.forEach(rule -> level.put(PddlNames.key(rule.predicate()), 0));
    List<List<Use>> uses = new ArrayList<>();
    for (DerivedPredicate rule : rules) {
      List<Use> out = new ArrayList<>();
      uses(rule.body(), true, out);
      uses.add(out);
    }
    // A chain of n derived predicates needs at most n - 1 negations to climb: past that, a cycle does.
    int limit = level.size();
    boolean changed = true;
    while (changed) {
      changed = false;
      for (int r = 0; r < rules.size(); r++) {
        String head = PddlNames.key(rules.get(r).predicate());
        for (Use use : uses.get(r)) {
          Integer used = level.get(use.predicate());
          if (used == null) {
            continue;
          }
          int needed = use.positive() ? used : used + 1;
          if (level.get(head) < needed) {
            if (needed > limit) {
              return new DerivedStrata(List.of(), Map.of(), rules.get(r));
            }
            level.put(head, needed);
            changed = true;
          }
        }
      }
    }
    List<List<DerivedPredicate>> strata = new ArrayList<>();
    for (DerivedPredicate rule : rules) {
      int at = level.get(PddlNames.key(rule.predicate()));
      while (strata.size() <= at) {
        strata.add(new ArrayList<>());
      }
      strata.get(at).add(rule);
    }
    // Numbered without gaps, so that strata().get(stratum(p)) holds p's rules.
    Map<String, Integer> compact = new LinkedHashMap<>();
    List<List<DerivedPredicate>> kept = new ArrayList<>();
    for (List<DerivedPredicate> stratum : strata) {
      if (!stratum.isEmpty()) {
        for (DerivedPredicate rule : stratum) {
          compact.put(PddlNames.key(rule.predicate()), kept.size());
        }
        kept.add(List.copyOf(stratum));
      }
    }
    return new DerivedStrata(Collections.unmodifiableList(kept), Collections.unmodifiableMap(compact), null);
  }

  public boolean isStratified() {
    return offender == null;
  }

  /** A rule through which its predicate depends on its own negation; empty when stratified. */
  public Optional<DerivedPredicate> offender() {
    return Optional.ofNullable(offender);
  }

  /** The rules stratum by stratum, lowest first, none empty; empty when not stratified or no rules. */
  public List<List<DerivedPredicate>> strata() {
    return strata;
  }

  /** The stratum of a derived predicate (an index into {@link #strata()}), -1 for one no rule derives. */
  public int stratum(String predicate) {
    return stratumOf.getOrDefault(PddlNames.key(predicate), -1);
  }

  /** One occurrence of a predicate in a rule's body, and whether it occurs negated. */
  private record Use(String predicate, boolean positive) {}

  private static void uses(Formula formula, boolean positive, List<Use> out) {
    if (formula instanceof Atom atom) {
      out.add(new Use(PddlNames.key(atom.predicate()), positive));
    } else if (formula instanceof Not not) {
      uses(not.operand(), !positive, out);
    } else if (formula instanceof And and) {
      and.operands().forEach(f -> uses(f, positive, out));
    } else if (formula instanceof Or or) {
      or.operands().forEach(f -> uses(f, positive, out));
    } else if (formula instanceof Imply imply) {
      uses(imply.antecedent(), !positive, out);
      uses(imply.consequent(), positive, out);
    } else if (formula instanceof Quantified quantified) {
      uses(quantified.body(), positive, out);
    }
    // Comparisons read no predicate; other constructs are not allowed in a rule's body (the checker says so).
  }
}
