package org.pddls.bench.resolve;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Atom;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Term;
import org.pddls.core.parser.PddlParser;
import org.pddls.resolver.AddedFact;
import org.pddls.resolver.Resolution;

/** The facts a resolution added, as {@code [predicate, arg1, ...]}, from the library or from the CLI's files. */
final class AddedFacts {

  private AddedFacts() {}

  static Set<List<String>> of(Resolution r) {
    Set<List<String>> out = new HashSet<>();
    for (AddedFact f : r.addedFacts()) {
      out.add(fact(f.atom()));
    }
    return out;
  }

  /** The positive init atoms of {@code resolved} that {@code input}'s init lacks. */
  static Set<List<String>> of(Path input, Path resolved) {
    PddlParser parser = PddlParser.create();
    Set<List<String>> before = atoms(parser.parseProblem(input, ErrorHandler.silent()));
    Set<List<String>> after = atoms(parser.parseProblem(resolved, ErrorHandler.silent()));
    after.removeAll(before);
    return after;
  }

  /** What differs between two fact sets, for a failed check: a few of the missing and of the unexpected. */
  static String difference(Set<List<String>> expected, Set<List<String>> actual) {
    Set<List<String>> missing = new HashSet<>(expected);
    missing.removeAll(actual);
    Set<List<String>> extra = new HashSet<>(actual);
    extra.removeAll(expected);
    return missing.size() + " missing " + sample(missing) + ", " + extra.size() + " unexpected " + sample(extra);
  }

  private static String sample(Set<List<String>> facts) {
    return facts.stream().limit(3).map(f -> "(" + String.join(" ", f) + ")").toList().toString();
  }

  private static Set<List<String>> atoms(Problem p) {
    Set<List<String>> out = new HashSet<>();
    for (InitElement e : p.init()) {
      if (e instanceof Atom a) {
        out.add(fact(a));
      }
    }
    return out;
  }

  private static List<String> fact(Atom a) {
    List<String> f = new ArrayList<>(a.arguments().size() + 1);
    f.add(a.predicate());
    for (Term t : a.arguments()) {
      f.add(t instanceof ObjectName o ? o.name() : t.toString());
    }
    return List.copyOf(f);
  }
}
