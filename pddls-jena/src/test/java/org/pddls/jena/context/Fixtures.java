package org.pddls.jena.context;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.ContextReference;
import org.pddls.core.model.Domain;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TermMapping;
import org.pddls.core.model.TypedName;

/**
 * Models built in code, with positions: entry {@code i} of a context sits on line {@code i + 2}, column 5,
 * its IRI at column 5 + term length + 3, as the parser would place {@code term - IRI} lines.
 */
final class Fixtures {

  private Fixtures() {}

  /** {@code "term", "iri", ...}; a term {@code "<"} makes the IRI a reference instead. */
  static Context contextIn(String file, String... pairs) {
    List<ContextEntry> entries = new ArrayList<>();
    for (int i = 0; i < pairs.length; i += 2) {
      int line = i / 2 + 2;
      String term = pairs[i];
      String iri = pairs[i + 1];
      SourceSpan at = new SourceSpan(file, line, 5, line, 5 + term.length() + 3 + iri.length());
      if (term.equals("<")) {
        IriRef.Form form = iri.contains(":") ? IriRef.Form.ANGLE : IriRef.Form.QUOTED;
        entries.add(new ContextReference(new IriRef(iri, form, at), at));
      } else {
        SourceSpan iriAt = new SourceSpan(file, line, 5 + term.length() + 3, line, at.endColumn());
        entries.add(
            new TermMapping(
                term, new IriRef(iri, JsonLdContexts.canonicalForm(iri, false), iriAt), at));
      }
    }
    return new Context(entries, new SourceSpan(file, 1, 3, pairs.length / 2 + 2, 5));
  }

  static Context context(String... pairs) {
    return contextIn("t.pddls", pairs);
  }

  /** A domain with predicates {@code available}, {@code clear}, action {@code pick-n-insert}. */
  static Domain demoDomain(Context c) {
    return Domain.builder("planners-demo2")
        .context(c)
        .type(TypedName.of("pillar", null))
        .type(TypedName.of("hole", null))
        .predicate(
            new PredicateDeclaration(
                "available", List.of(TypedName.of("?p", "pillar")), SourceSpan.NONE))
        .predicate(
            new PredicateDeclaration("clear", List.of(TypedName.of("?h", "hole")), SourceSpan.NONE))
        .structure(
            new org.pddls.core.model.Action(
                "pick-n-insert",
                List.of(TypedName.of("?p", "pillar"), TypedName.of("?h", "hole")),
                null,
                null,
                SourceSpan.NONE))
        .build();
  }

  static Problem problem(Context c, String... objects) {
    Problem.Builder b = Problem.builder("p1", "planners-demo2").context(c);
    for (String o : objects) {
      b.object(TypedName.of(o, "pillar"));
    }
    return b.build();
  }
}
