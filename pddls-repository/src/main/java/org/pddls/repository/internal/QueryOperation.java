package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.query.QueryParseException;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.exec.QueryExec;
import org.apache.jena.sparql.exec.RowSet;
import org.apache.jena.sparql.graph.GraphFactory;
import org.pddls.reasoning.cp.QueryCalls;
import org.pddls.repository.QueryResult;
import org.pddls.repository.RepositoryException;

/**
 * {@code repo query}: one read-only SPARQL query (SELECT, ASK, CONSTRUCT, DESCRIBE) with a timeout and a cap on
 * the rows or triples kept. The text must parse as a query: an update does not, and is refused before anything
 * is sent. {@code SERVICE} is refused too: a query never makes the store fetch from elsewhere; so are java: and
 * script functions, which would run code in this process ({@link QueryCalls}, the rules' check).
 */
public final class QueryOperation {

  private QueryOperation() {}

  public static QueryResult run(Store store, String sparql, long timeoutMillis, int cap, String source) {
    Optional<String> unparsable = QueryCalls.refusalBeforeParsing(sparql);
    if (unparsable.isPresent()) {
      throw new RepositoryException(source, "repo-bad-query", unparsable.get(), "flatten the query");
    }
    Query query;
    try {
      query = QueryFactory.create(sparql);
    } catch (QueryParseException e) {
      boolean looksLikeUpdate = sparql.matches("(?is).*\\b(INSERT|DELETE|LOAD|CLEAR|DROP|CREATE|COPY|MOVE|ADD)\\b.*")
          && !sparql.matches("(?is)\\s*(PREFIX\\s+\\S*\\s*<[^>]*>\\s*|BASE\\s*<[^>]*>\\s*)*(SELECT|ASK|CONSTRUCT|DESCRIBE)\\b.*");
      if (looksLikeUpdate) {
        throw new RepositoryException(source, "repo-update-refused",
            "this is an update; repo query runs read-only queries only (SELECT, ASK, CONSTRUCT, DESCRIBE)",
            "change the repository with pddls repo add / remove");
      }
      throw new RepositoryException(source, "repo-bad-query",
          "not a SPARQL query: " + String.valueOf(e.getMessage()).replaceAll("\\s+", " "), "fix the query");
    }
    Optional<QueryCalls.Refusal> refusal = QueryCalls.refusal(query);
    if (refusal.isPresent() && refusal.get().kind() == QueryCalls.Kind.SERVICE) {
      throw new RepositoryException(source, "repo-service-refused", "SERVICE is not allowed in repository queries",
          "query the other endpoint yourself");
    }
    if (refusal.isPresent()) {
      throw new RepositoryException(source, "repo-function-refused", "the query calls <" + refusal.get().what()
          + ">: " + (refusal.get().kind() == QueryCalls.Kind.JAVA
              ? "java: functions load classes by name" : "script functions run code") + " and are refused",
          "use the SPARQL 1.1 built-in functions");
    }
    return store.call(link -> {
      try (QueryExec exec = link.newQuery().query(query).timeout(timeoutMillis, TimeUnit.MILLISECONDS).build()) {
        if (query.isSelectType()) {
          RowSet rows = exec.select();
          List<Var> vars = rows.getResultVars();
          List<List<Node>> out = new ArrayList<>();
          boolean truncated = false;
          while (rows.hasNext()) {
            Binding b = rows.next();
            if (out.size() == cap) {
              truncated = true;
              break;
            }
            List<Node> row = new ArrayList<>(vars.size());
            vars.forEach(v -> row.add(b.get(v)));
            out.add(row);
          }
          return new QueryResult("SELECT", vars.stream().map(Var::getVarName).toList(), out, truncated, false, null);
        }
        if (query.isAskType()) {
          return new QueryResult("ASK", List.of(), List.of(), false, exec.ask(), null);
        }
        Graph g = query.isConstructType() ? exec.construct() : exec.describe();
        Graph capped = GraphFactory.createDefaultGraph();
        boolean truncated = false;
        var it = g.find();
        while (it.hasNext()) {
          if (capped.size() == cap) {
            truncated = true;
            break;
          }
          capped.add(it.next());
        }
        capped.getPrefixMapping().setNsPrefixes(query.getPrefixMapping());
        return new QueryResult(query.isConstructType() ? "CONSTRUCT" : "DESCRIBE", List.of(), List.of(), truncated,
            false, capped);
      }
    });
  }

}
