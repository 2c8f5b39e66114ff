package org.pddls.repository;

import java.util.List;
import org.apache.jena.graph.Graph;

/**
 * The answer to a read-only SPARQL query: rows of a SELECT (each value in N-Triples form, "" when unbound),
 * the boolean of an ASK, or the graph of a CONSTRUCT or DESCRIBE.
 *
 * @param kind SELECT, ASK, CONSTRUCT or DESCRIBE
 * @param variables the SELECT's variables, in order
 * @param rows the SELECT's rows, at most the cap
 * @param truncated true when the SELECT had more rows than the cap (or the graph more triples)
 * @param ask the ASK's answer
 * @param graph the CONSTRUCT's or DESCRIBE's graph
 */
public record QueryResult(String kind, List<String> variables, List<List<org.apache.jena.graph.Node>> rows,
    boolean truncated, boolean ask, Graph graph) {
  public QueryResult {
    variables = List.copyOf(variables);
    rows = List.copyOf(rows);
  }
}
