package org.pddls.repository;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import org.apache.jena.fuseki.main.FusekiServer;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.sparql.graph.GraphFactory;
import org.apache.jena.system.Txn;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;

/**
 * An embedded add is written by a writer thread, one domain at a time, while the next files are read: it
 * stores what one SPARQL Update request stores, is all or nothing when a file fails after many were written,
 * and stays one transaction beside readers and another add.
 */
class PipelinedAddTest {

  private static final ErrorHandler SILENT = ErrorHandler.silent();
  private static final String CHANGE_STAMP = "uri:pddls#changeStamp";

  @TempDir Path work;

  @Test
  void theEmbeddedStoreHoldsWhatOneRequestToAFusekiStoreHolds() throws Exception {
    List<Path> first = new ArrayList<>(GeneratedDomains.write(work.resolve("gen"), 45, 4));
    first.addAll(Scenario.all());
    Path changedArm = work.resolve("changed/arm-domain.pddls");
    Files.createDirectories(changedArm.getParent());
    Files.writeString(changedArm, Files.readString(Scenario.ARM).replace("(:action place", "(:action put-down"));
    List<Path> second = new ArrayList<>(GeneratedDomains.write(work.resolve("more"), 60, 4).subList(45, 60));
    second.add(changedArm);
    second.addAll(first.subList(0, 10));

    Path folder = work.resolve("fuseki-tdb2");
    DatasetGraph remoteData = DatabaseMgr.connectDatasetGraph(folder.toString());
    FusekiServer server = FusekiServer.create().loopback(true).port(0).add("/skills", remoteData).build().start();
    try (SkillRepository embedded = SkillRepository.open(work.resolve("embedded"));
        SkillRepository remote = SkillRepository.connect(
            RemoteEndpoint.builder("http://127.0.0.1:" + server.getHttpPort() + "/skills").build())) {
      for (List<Path> files : List.of(first, second)) {
        AddResult a = embedded.add(files, null, SILENT);
        AddResult b = remote.add(files, null, SILENT);
        assertEquals(b.added(), a.added());
        assertEquals(b.replaced(), a.replaced());
        assertEquals(b.unchanged(), a.unchanged());
        assertEquals(b.knowledge(), a.knowledge());
        assertEquals(b.triples(), a.triples());
      }
      assertEquals(2, embedded.domains().stream().filter(d -> d.name().equals("pick-and-place-arm"))
          .findFirst().orElseThrow().version());
      assertSameContent(remoteData, embedded.localDataset().orElseThrow());
      embedded.export(work.resolve("export-embedded"));
      remote.export(work.resolve("export-remote"));
      try (var files = Files.list(work.resolve("export-remote"))) {
        for (Path f : files.toList()) {
          assertArrayEquals(Files.readAllBytes(f), Files.readAllBytes(work.resolve("export-embedded")
              .resolve(f.getFileName())), f::toString);
        }
      }
    } finally {
      server.stop();
      TDBInternal.expel(remoteData);
    }
  }

  @Test
  void aBadFileAfterManyDomainsWereWrittenLeavesTheRepositoryAsItWas() throws Exception {
    // More domains before the bad file than the writer's queue holds: the writer has applied some of them
    // (and the replacement's deletions) inside the transaction when the bad file is read.
    List<Path> generated = GeneratedDomains.write(work.resolve("gen"), 80, 3);
    Path changedArm = work.resolve("changed/arm-domain.pddls");
    Files.createDirectories(changedArm.getParent());
    Files.writeString(changedArm, Files.readString(Scenario.ARM).replace("(:action place", "(:action put-down"));
    Path bad = work.resolve("broken.pddls");
    Files.writeString(bad, "(define (domain broken) (:predicates (p)) (:action a :effect (q)))");
    Path alsoBad = work.resolve("also-broken.pddls");
    Files.writeString(alsoBad, "(define (domain also-broken) (:predicates (p)) (:action a :effect (r)))");
    try (SkillRepository repo = SkillRepository.open(work.resolve("repo"))) {
      repo.add(Scenario.all(), null, SILENT);
      Set<String> before = quads(repo.localDataset().orElseThrow());
      List<Path> files = new ArrayList<>();
      files.add(changedArm);
      files.addAll(generated.subList(0, 70));
      files.add(bad);
      files.addAll(generated.subList(70, 80));
      files.add(alsoBad);
      InputException e = assertThrows(InputException.class, () -> repo.add(files, null, SILENT));
      assertTrue(e.errors().stream().anyMatch(d -> d.span().file().endsWith("broken.pddls")), e::getMessage);
      assertTrue(e.errors().stream().anyMatch(d -> d.span().file().endsWith("also-broken.pddls")), e::getMessage);
      assertEquals(before, quads(repo.localDataset().orElseThrow()));
      assertEquals(4, repo.domains().size());
      assertEquals(1, repo.domains().stream().filter(d -> d.name().equals("pick-and-place-arm"))
          .findFirst().orElseThrow().version());
    }
  }

  @Test
  void readersSeeTheRepositoryBeforeOrAfterAnAddAndTwoAddsAtOnceBothLand() throws Exception {
    List<Path> many = GeneratedDomains.write(work.resolve("gen"), 60, 3);
    ExecutorService pool = Executors.newFixedThreadPool(3);
    try (SkillRepository repo = SkillRepository.open(work.resolve("repo"))) {
      repo.add(many.subList(0, 10), null, SILENT);
      AtomicBoolean adding = new AtomicBoolean(true);
      ConcurrentLinkedQueue<Integer> seen = new ConcurrentLinkedQueue<>();
      Future<?> reader = pool.submit(() -> {
        while (adding.get()) {
          seen.add(repo.domains().size());
        }
      });
      Future<AddResult> one = pool.submit(() -> repo.add(many.subList(10, 60), null, SILENT));
      Future<AddResult> other = pool.submit(() -> repo.add(Scenario.all(), null, SILENT));
      assertEquals(50, one.get().added().size());
      assertEquals(4, other.get().added().size());
      adding.set(false);
      reader.get();
      assertEquals(64, repo.domains().size());
      // Each add is one transaction: a reader sees none of it or all of it.
      assertTrue(Set.of(10, 14, 60, 64).containsAll(new HashSet<>(seen)), () -> new TreeSet<>(seen).toString());
    } finally {
      pool.shutdownNow();
    }
  }

  /** Every quad of the dataset, as text: blank nodes keep their labels inside one store. */
  private static Set<String> quads(DatasetGraph dataset) {
    return Txn.calculateRead(dataset, () -> {
      Set<String> out = new HashSet<>();
      dataset.find().forEachRemaining(q -> out.add(q.toString()));
      return out;
    });
  }

  /** The same named graphs, each isomorphic (the catalog's change stamp, fresh in each store, left out). */
  private static void assertSameContent(DatasetGraph expected, DatasetGraph actual) {
    Set<Node> names = Txn.calculateRead(expected, () -> graphNames(expected));
    assertEquals(names, Txn.calculateRead(actual, () -> graphNames(actual)));
    for (Node name : names) {
      Graph e = Txn.calculateRead(expected, () -> copy(expected, name));
      Graph a = Txn.calculateRead(actual, () -> copy(actual, name));
      assertEquals(e.size(), a.size(), name::toString);
      assertTrue(e.isIsomorphicWith(a), name::toString);
    }
  }

  private static Set<Node> graphNames(DatasetGraph dataset) {
    Set<Node> out = new HashSet<>();
    dataset.listGraphNodes().forEachRemaining(out::add);
    return out;
  }

  private static Graph copy(DatasetGraph dataset, Node name) {
    Graph out = GraphFactory.createDefaultGraph();
    dataset.find(name, Node.ANY, Node.ANY, Node.ANY).forEachRemaining(q -> {
      if (!q.getPredicate().getURI().equals(CHANGE_STAMP)) {
        out.add(q.asTriple());
      }
    });
    return out;
  }
}
