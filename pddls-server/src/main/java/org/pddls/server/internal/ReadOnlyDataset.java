package org.pddls.server.internal;

import java.time.Duration;
import org.apache.jena.fuseki.server.DataService;
import org.apache.jena.fuseki.server.Endpoint;
import org.apache.jena.fuseki.server.Operation;
import org.apache.jena.query.ARQ;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.sparql.util.Context;

/**
 * The repository's dataset as Fuseki publishes it: SPARQL query at {@code sparql} and the Graph Store
 * Protocol's reads at {@code data}, nothing else. No update endpoint exists (an update sent to either is
 * refused by Fuseki, which dispatches by operation), queries may not call out with {@code SERVICE}, and each
 * query is bounded by the service's longest request time.
 */
public final class ReadOnlyDataset {

  private ReadOnlyDataset() {}

  public static DataService service(DatasetGraph dataset, Duration queryTimeout) {
    Context query = new Context();
    query.set(ARQ.httpServiceAllowed, false);
    query.set(ARQ.queryTimeout, Long.toString(queryTimeout.toMillis()));
    return DataService.newBuilder(dataset).withStdServices(false)
        .addEndpoint(Endpoint.create().operation(Operation.Query).endpointName("sparql").context(query).build())
        .addEndpoint(Endpoint.create().operation(Operation.GSP_R).endpointName("data").context(query).build())
        .build();
  }
}
