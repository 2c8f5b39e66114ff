package org.pddls.reasoning.cp.internal;

import java.time.Duration;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.query.ARQ;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryCancelledException;
import org.apache.jena.sparql.ARQConstants;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.exec.QueryExec;
import org.apache.jena.sparql.exec.RowSet;
import org.pddls.reasoning.cp.ConditionalRule;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.cp.PredicateSignature;

/** Evaluates one SPARQL rule with Jena ARQ: read-only, no SERVICE, bounded in time and result size. */
final class SparqlRuleRunner {

  private SparqlRuleRunner() {}

  /** A rule's facts; {@code distinct} when they are known to have no duplicates (a SELECT DISTINCT). */
  record Facts(List<EstablishedFact> facts, boolean distinct) {
    static final Facts NONE = new Facts(List.of(), true);
  }

  static Facts run(
      ConditionalRule rule, PredicateSignature signature, Graph data, CpSettings settings, StageDiagnostics reporter) {
    SparqlCheck.Outcome outcome = SparqlCheck.check(rule.body(), rule.describe());
    if (!outcome.ok()) {
      if (outcome.line() > 0) {
        reporter.errorInside(outcome.line(), outcome.column(), outcome.code(), outcome.message(), outcome.hint());
      } else {
        reporter.error(outcome.code(), outcome.message(), outcome.hint());
      }
      return Facts.NONE;
    }
    Query query = outcome.query();
    if (!arityFits(rule, query, signature, reporter)) {
      return Facts.NONE;
    }
    FactSink sink = new FactSink(rule, settings.maxResults(), reporter);
    // DISTINCT without LIMIT/OFFSET is applied to the rows as they stream in (see DistinctRows); with them
    // ARQ must apply it before cutting.
    boolean ownDistinct = outcome.withoutDistinct() != null;
    Query executed = ownDistinct ? outcome.withoutDistinct() : query;
    Duration timeout = settings.ruleTimeout();
    try (QueryExec exec = QueryExec.graph(data)
        .query(executed)
        .timeout(timeout.toMillis(), TimeUnit.MILLISECONDS)
        .set(ARQ.httpServiceAllowed, false)
        .set(ARQConstants.sysOptimizerFactory, RuleOptimizer.INSTANCE)
        .build()) {
      if (query.isAskType()) {
        if (exec.ask()) {
          sink.add(List.of());
        }
      } else if (query.isSelectType()) {
        collectRows(exec.select(), query.getProjectVars(), sink, ownDistinct ? new DistinctRows() : null);
      } else {
        collectTriples(rule, exec.constructTriples(), sink, reporter);
      }
    } catch (FactSink.CapExceeded e) {
      sink.capError();
      return Facts.NONE;
    } catch (QueryCancelledException e) {
      reporter.error(Codes.TIMEOUT,
          rule.describe() + " timed out after " + timeout.toMillis() + " ms: nothing established",
          "raise the timeout or simplify the query");
      return Facts.NONE;
    } catch (RuntimeException e) {
      reporter.error(Codes.FORM_REFUSED,
          rule.describe() + " failed: " + SparqlCheck.firstLine(e.getMessage()), "");
      return Facts.NONE;
    }
    return new Facts(sink.facts(), query.isSelectType() && query.isDistinct());
  }

  private static boolean arityFits(
      ConditionalRule rule, Query query, PredicateSignature signature, StageDiagnostics reporter) {
    if (query.isSelectType() && query.isQueryResultStar()) {
      reporter.error(Codes.ARITY, rule.describe() + " is SELECT *: the argument order is not defined",
          "select one variable per argument, in argument order");
      return false;
    }
    int given = query.isAskType() ? 0 : query.isConstructType() ? 2 : query.getProjectVars().size();
    if (signature.hasArity() && signature.arity() != given) {
      String form = query.isAskType() ? "an ASK query (0-ary)"
          : query.isConstructType() ? "a CONSTRUCT query (binary)"
          : "a SELECT of " + given + " variable" + (given == 1 ? "" : "s");
      reporter.error(Codes.ARITY,
          rule.describe() + " is " + form + ", but the predicate has " + signature.arity() + " argument"
              + (signature.arity() == 1 ? "" : "s"),
          "SELECT one variable per argument in argument order; ASK for 0-ary; CONSTRUCT for binary");
      return false;
    }
    return true;
  }

  /** {@code distinct}: null when ARQ already made the rows distinct (or the query did not ask). */
  private static void collectRows(RowSet rows, List<Var> vars, FactSink sink, DistinctRows distinct) {
    int width = vars.size();
    while (rows.hasNext()) {
      Binding b = rows.next();
      // A loop, not a stream per row (177,665 rows at the scaled pegs and holes, N = 1000); unbound: null.
      Node[] nodes = new Node[width];
      for (int i = 0; i < width; i++) {
        nodes[i] = b.get(vars.get(i));
      }
      List<Node> row = Arrays.asList(nodes);
      if (distinct != null && !distinct.firstTime(row)) {
        continue;
      }
      sink.count();
      sink.add(row);
    }
  }

  private static void collectTriples(
      ConditionalRule rule, Iterator<Triple> triples, FactSink sink, StageDiagnostics reporter) {
    long foreign = 0;
    while (triples.hasNext()) {
      Triple t = triples.next();
      sink.count();
      Node p = t.getPredicate();
      if (p.isURI() && p.getURI().equals(rule.predicate())) {
        sink.add(List.of(t.getSubject(), t.getObject()));
      } else {
        foreign++;
      }
    }
    if (foreign > 0) {
      reporter.warning(Codes.FOREIGN_TRIPLES,
          rule.describe() + " constructed " + foreign + " triple" + (foreign == 1 ? "" : "s")
              + " with another predicate: ignored",
          "a rule establishes its own predicate only");
    }
  }
}
