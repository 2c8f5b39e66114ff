package org.pddls.repository;

import java.nio.file.Files;
import java.nio.file.Path;
import org.apache.jena.fuseki.main.FusekiServer;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.system.Txn;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;

/**
 * The repository suite against a real SPARQL 1.1 endpoint: Fuseki (jena-fuseki-main) in-process on a
 * loopback port the OS picks, over a TDB2 dataset, reached over HTTP (query, update, Graph Store Protocol).
 * One server for the class; each test starts from the dataset emptied.
 */
class FusekiRepositoryTest extends RepositoryContract {

  private static FusekiServer server;
  private static DatasetGraph dataset;
  private static Path folder;

  @BeforeAll
  static void startServer() throws Exception {
    folder = Files.createTempDirectory("pddls-fuseki-tdb2-");
    dataset = DatabaseMgr.connectDatasetGraph(folder.toString());
    server = FusekiServer.create().loopback(true).port(0).add("/skills", dataset).build().start();
  }

  @AfterAll
  static void stopServer() throws Exception {
    server.stop();
    TDBInternal.expel(dataset);
    try (var files = Files.walk(folder)) {
      files.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
    }
  }

  @Override
  SkillRepository newRepository() {
    Txn.executeWrite(dataset, dataset::clear);
    return anotherClient();
  }

  @Override
  SkillRepository anotherClient() {
    return SkillRepository.connect(
        RemoteEndpoint.builder("http://127.0.0.1:" + server.getHttpPort() + "/skills").build());
  }
}
