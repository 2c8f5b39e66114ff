package org.pddls.reasoning.cp;

import java.util.Optional;
import org.apache.jena.query.Query;
import org.pddls.reasoning.cp.internal.SparqlCheck;

/**
 * What a read-only query over local data must not call, found as the rules' check finds it (every pattern,
 * EXISTS, subquery, ORDER BY, GROUP BY and aggregate): a {@code SERVICE} (the store would fetch from
 * elsewhere), a script function, or a {@code java:} function or property function (ARQ loads the class it
 * names). For other modules that run users' queries, such as the skill repository's {@code repo query}.
 */
public final class QueryCalls {

  /** What kind of call is refused. */
  public enum Kind { SERVICE, SCRIPT, JAVA }

  /** The refused call: its kind and the IRI (or endpoint) it names. */
  public record Refusal(Kind kind, String what) {}

  private QueryCalls() {}

  /**
   * Why a query's text is refused before it is parsed, or empty: nested deeper than the rules' limit (ARQ's
   * parser recurses; the message gives the line and column).
   */
  public static Optional<String> refusalBeforeParsing(String text) {
    return Optional.ofNullable(SparqlCheck.tooDeep(text));
  }

  /** The first refused call of the query, or empty when it reads the local data only. */
  public static Optional<Refusal> refusal(Query query) {
    SparqlCheck.Calls calls = SparqlCheck.calls(query);
    if (!calls.services().isEmpty()) {
      return Optional.of(new Refusal(Kind.SERVICE, calls.services().get(0)));
    }
    if (!calls.javaCalls().isEmpty()) {
      return Optional.of(new Refusal(Kind.JAVA, calls.javaCalls().get(0)));
    }
    if (!calls.scripts().isEmpty()) {
      return Optional.of(new Refusal(Kind.SCRIPT, calls.scripts().get(0)));
    }
    return Optional.empty();
  }
}
