package org.pddls.repository;

import org.apache.jena.fuseki.main.FusekiServer;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.junit.jupiter.api.AfterEach;

/**
 * The repository suite against a real SPARQL 1.1 endpoint: Fuseki (jena-fuseki-main) in-process on a
 * loopback port the OS picks, over a TDB2 dataset, reached over HTTP (query, update, Graph Store Protocol).
 */
class FusekiRepositoryTest extends RepositoryContract {

  private FusekiServer server;
  private DatasetGraph dataset;

  @Override
  SkillRepository newRepository() {
    dataset = DatabaseMgr.connectDatasetGraph(work.resolve("fuseki-tdb2").toString());
    server = FusekiServer.create().loopback(true).port(0).add("/skills", dataset).build().start();
    return SkillRepository.connect(
        RemoteEndpoint.builder("http://127.0.0.1:" + server.getHttpPort() + "/skills").build());
  }

  @AfterEach
  void stopServer() {
    if (server != null) {
      server.stop();
    }
    if (dataset != null) {
      TDBInternal.expel(dataset);
    }
  }
}
