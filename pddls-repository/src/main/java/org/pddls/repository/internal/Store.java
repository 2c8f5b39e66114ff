package org.pddls.repository.internal;

import java.io.IOException;
import java.net.Authenticator;
import java.net.ConnectException;
import java.net.PasswordAuthentication;
import java.net.http.HttpClient;
import java.net.http.HttpConnectTimeoutException;
import java.net.http.HttpTimeoutException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.Function;
import org.apache.jena.atlas.web.HttpException;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.query.Query;
import org.apache.jena.rdflink.RDFLink;
import org.apache.jena.rdflink.RDFLinkHTTP;
import org.apache.jena.sparql.core.DatasetGraph;
import org.apache.jena.sparql.core.Quad;
import org.apache.jena.sparql.core.Var;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.exec.QueryExec;
import org.apache.jena.sparql.exec.RowSet;
import org.apache.jena.sparql.exec.UpdateExec;
import org.apache.jena.sparql.syntax.syntaxtransform.QueryTransformOps;
import org.apache.jena.system.Txn;
import org.apache.jena.tdb2.DatabaseMgr;
import org.apache.jena.tdb2.sys.TDBInternal;
import org.apache.jena.update.UpdateRequest;
import org.pddls.repository.RemoteEndpoint;
import org.pddls.repository.RepositoryException;

/**
 * The one door to the RDF store, over Jena's {@link RDFLink}: an embedded TDB2 dataset in a folder, or a
 * remote SPARQL 1.1 store with the Graph Store Protocol. Every change is one {@link UpdateRequest}: TDB2 runs
 * it in one write transaction, a SPARQL 1.1 store as one request (Fuseki: one transaction), so a change is
 * all-or-nothing on both. Queries take their values by {@link #bind} (Jena's syntax-level substitution),
 * never by splicing text. A remote operation runs under a deadline (the read timeout), so that a slow or
 * silent endpoint ends in a {@link RepositoryException}, never a hang.
 */
public final class Store implements AutoCloseable {

  private final String location;
  private final RDFLink link;
  private final DatasetGraph local;
  private final Duration deadline;
  private final ExecutorService remoteCalls;

  private Store(String location, RDFLink link, DatasetGraph local, Duration deadline) {
    this.location = location;
    this.link = link;
    this.local = local;
    this.deadline = deadline;
    this.remoteCalls = local != null ? null : Executors.newCachedThreadPool(r -> {
      Thread t = new Thread(r, "pddls-repository-http");
      t.setDaemon(true);
      return t;
    });
  }

  /** Opens (creating if needed) the TDB2 dataset in {@code folder}. */
  public static Store local(Path folder) {
    String where = folder.toString();
    if (Files.exists(folder) && !Files.isDirectory(folder)) {
      throw new RepositoryException(where, "repo-not-a-folder", "exists and is not a folder",
          "give a folder for --repo (created if missing)");
    }
    try {
      Files.createDirectories(folder);
      DatasetGraph dsg = DatabaseMgr.connectDatasetGraph(where);
      // COPY: graphs handed out are copies taken in a read transaction, usable after it.
      return new Store(where, RDFLink.connect(dsg, org.apache.jena.rdfconnection.Isolation.COPY), dsg, null);
    } catch (IOException e) {
      throw new RepositoryException(where, "repo-cannot-open", "cannot create the folder: " + e.getMessage(),
          "check the path and its permissions");
    } catch (RuntimeException e) {
      if (isLockFailure(e)) {
        throw new RepositoryException(where, "repo-locked",
            "the repository folder is held by another process" + holder(folder),
            "wait for it to finish, or stop it; one process at a time opens a TDB2 folder");
      }
      throw new RepositoryException(where, "repo-cannot-open", "cannot open the repository: " + e.getMessage(),
          "check that the folder is a PDDLS repository (pddls repo init)");
    }
  }

  /** Connects to a SPARQL 1.1 + Graph Store Protocol endpoint; nothing is sent until the first call. */
  public static Store remote(RemoteEndpoint endpoint) {
    HttpClient.Builder http = HttpClient.newBuilder()
        .connectTimeout(endpoint.connectTimeout())
        .followRedirects(HttpClient.Redirect.NEVER)
        // HTTP/1.1 as Jena's own client: an h2c upgrade offered on every request only costs round trips.
        .version(HttpClient.Version.HTTP_1_1);
    if (endpoint.hasCredentials()) {
      String user = endpoint.user();
      char[] password = endpoint.password().toCharArray();
      http.authenticator(new Authenticator() {
        @Override
        protected PasswordAuthentication getPasswordAuthentication() {
          return new PasswordAuthentication(user, password);
        }
      });
    }
    RDFLink link = RDFLinkHTTP.newBuilder()
        .destination(endpoint.dataset().toString())
        .queryEndpoint(endpoint.query().toString())
        .updateEndpoint(endpoint.update().toString())
        .gspEndpoint(endpoint.data().toString())
        .httpClient(http.build())
        .build();
    Duration deadline = endpoint.readTimeout().plus(endpoint.connectTimeout());
    return new Store(endpoint.dataset().toString(), link, null, deadline);
  }

  public String location() {
    return location;
  }

  public boolean isLocal() {
    return local != null;
  }

  /** The folder's TDB2 dataset, for the size on disk and tests; null for a remote store. */
  public DatasetGraph localDataset() {
    return local;
  }

  /** {@code query} with each {@code ?var} replaced by its node: Jena's syntax-level substitution. */
  public static Query bind(Query query, Map<String, Node> values) {
    Map<Var, Node> vars = new java.util.HashMap<>();
    values.forEach((k, v) -> vars.put(Var.alloc(k), v));
    return QueryTransformOps.replaceVars(query, vars);
  }

  /** The rows of a SELECT, all of them. */
  public List<Binding> select(Query query) {
    return call(l -> {
      try (QueryExec exec = l.query(query)) {
        RowSet rows = exec.select();
        List<Binding> out = new ArrayList<>();
        // Copied node by node inside the transaction: TDB2's bindings resolve their nodes lazily.
        rows.forEachRemaining(b -> {
          org.apache.jena.sparql.engine.binding.BindingBuilder copy =
              org.apache.jena.sparql.engine.binding.BindingBuilder.create();
          b.forEach(copy::add);
          out.add(copy.build());
        });
        return out;
      }
    });
  }

  /** Runs {@code work} with the link, translating the store's failures into a {@link RepositoryException}. */
  public <T> T call(Function<RDFLink, T> work) {
    return call(work, false);
  }

  private <T> T call(Function<RDFLink, T> work, boolean write) {
    if (local != null) {
      try {
        // Reads in a read transaction (results are consumed inside it), changes in one write transaction.
        return write ? Txn.calculateWrite(local, () -> work.apply(link))
            : Txn.calculateRead(local, () -> work.apply(link));
      } catch (RepositoryException e) {
        throw e;
      } catch (RuntimeException e) {
        if (e.getClass().getName().contains("QueryCancelled")) {
          throw new RepositoryException(location, "repo-timeout", "the query ran out of time",
              "raise the timeout or narrow the query");
        }
        throw e;
      }
    }
    Future<T> future = remoteCalls.submit(() -> work.apply(link));
    try {
      return future.get(deadline.toMillis(), TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      future.cancel(true);
      throw new RepositoryException(location, "repo-timeout",
          "the endpoint did not answer within " + deadline.toSeconds() + " s",
          "check that the endpoint is up, or raise --read-timeout");
    } catch (InterruptedException e) {
      future.cancel(true);
      Thread.currentThread().interrupt();
      throw new RepositoryException(location, "repo-interrupted", "interrupted", "");
    } catch (ExecutionException e) {
      throw translate(e.getCause());
    }
  }

  /** One change, all or nothing. */
  public void update(UpdateRequest request) {
    call(l -> {
      l.update(request);
      return null;
    }, true);
  }

  /**
   * One change, all or nothing: in TDB2 one write transaction that runs the deletions and then adds the quads
   * to the dataset directly (no {@code INSERT DATA} to build and execute); in a remote store one SPARQL Update
   * request.
   */
  public void apply(ContentWrites writes) {
    if (local == null) {
      update(writes.request());
      return;
    }
    UpdateRequest deletes = writes.deletes();
    List<Quad> inserts = writes.inserts();
    call(l -> {
      UpdateExec.dataset(local).update(deletes).execute();
      for (Quad q : inserts) {
        local.add(q);
      }
      return null;
    }, true);
  }

  /**
   * One change written piece by piece, all or nothing: in TDB2 one write transaction on a writer thread that
   * inserts while the caller prepares the next piece ({@link TdbPipelinedChange}); in a remote store the pieces
   * sent as one SPARQL Update request on commit.
   */
  public ChangeWriter beginChange() {
    return local != null ? new TdbPipelinedChange(location, local) : new OneRequestChange(this);
  }

  /** A copy of a named graph (Graph Store Protocol GET on an endpoint). */
  public Graph graph(Node name) {
    try {
      return call(l -> l.get(name));
    } catch (RepositoryException e) {
      if (!e.code().equals("repo-not-found")) {
        throw e;
      }
      // The Graph Store Protocol answers 404 for a graph with no triples: an empty graph, if the dataset
      // itself answers queries.
      call(l -> l.queryAsk(ASK_ANYTHING));
      return org.apache.jena.sparql.graph.GraphFactory.createDefaultGraph();
    }
  }

  private static final Query ASK_ANYTHING = org.apache.jena.query.QueryFactory.create("ASK {}");

  private RepositoryException translate(Throwable cause) {
    if (cause instanceof RepositoryException r) {
      return r;
    }
    for (Throwable t = cause; t != null; t = t.getCause()) {
      int status = t instanceof HttpException h ? h.getStatusCode()
          : t instanceof org.apache.jena.sparql.engine.http.QueryExceptionHTTP q ? q.getStatusCode() : -1;
      if (t instanceof java.io.IOException && String.valueOf(t.getMessage()).contains("authentication attempts")) {
        status = 401;
      }
      if (status > 0) {
        if (status == 401 || status == 403) {
          return new RepositoryException(location, "repo-unauthorized",
              "the endpoint refused the credentials (HTTP " + status + ")",
              "give a user and password with --credentials FILE or PDDLS_REPO_USER/PDDLS_REPO_PASSWORD");
        }
        if (status == 404) {
          return new RepositoryException(location, "repo-not-found", "no such dataset (HTTP 404)",
              "check the dataset URL and the endpoint names");
        }
        return new RepositoryException(location, "repo-endpoint-error",
            "the endpoint answered HTTP " + status + (t instanceof HttpException h ? firstLine(h.getResponse()) : ""),
            status >= 500 ? "the store failed: try again later, or look at its log" : "check the request");
      }
      if (t instanceof HttpConnectTimeoutException || t instanceof ConnectException) {
        return new RepositoryException(location, "repo-unreachable", "cannot connect to the endpoint",
            "check that it is up and the URL is right");
      }
      if (t instanceof HttpTimeoutException) {
        return new RepositoryException(location, "repo-timeout", "the endpoint did not answer in time",
            "check that the endpoint is up, or raise --read-timeout");
      }
    }
    if (cause instanceof HttpException || cause instanceof org.apache.jena.sparql.engine.http.QueryExceptionHTTP) {
      return new RepositoryException(location, "repo-unreachable",
          "cannot talk to the endpoint: " + cause.getMessage(), "check that it is up and the URL is right");
    }
    if (cause instanceof RuntimeException r) {
      throw r;
    }
    throw new IllegalStateException(cause);
  }

  private static String firstLine(String body) {
    if (body == null || body.isBlank()) {
      return "";
    }
    String line = body.strip().lines().findFirst().orElse("");
    return ": " + (line.length() > 200 ? line.substring(0, 200) + "..." : line);
  }

  private static boolean isLockFailure(Throwable e) {
    for (Throwable t = e; t != null; t = t.getCause()) {
      String name = t.getClass().getSimpleName();
      String message = String.valueOf(t.getMessage()).toLowerCase(java.util.Locale.ROOT);
      if (name.equals("AlreadyLocked") || message.contains("lock")) {
        return true;
      }
    }
    return false;
  }

  /** {@code " (process 1234)"} from TDB2's lock file, or nothing when it cannot be read. */
  private static String holder(Path folder) {
    try {
      Path lock = folder.resolve("tdb.lock");
      String pid = Files.readString(lock, StandardCharsets.US_ASCII).strip();
      return pid.isEmpty() ? "" : " (process " + pid + ")";
    } catch (IOException e) {
      return "";
    }
  }

  @Override
  public void close() {
    if (local != null) {
      link.close();
      // Releases the folder's lock: another process may open it after this one closed it.
      TDBInternal.expel(local);
    } else {
      link.close();
      remoteCalls.shutdownNow();
    }
  }
}
