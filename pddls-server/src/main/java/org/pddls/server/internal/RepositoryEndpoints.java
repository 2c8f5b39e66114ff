package org.pddls.server.internal;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.servlet.http.HttpServletRequest;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;
import org.pddls.repository.AddResult;
import org.pddls.repository.DomainEntry;
import org.pddls.repository.RepositoryException;
import org.pddls.repository.RepositoryListing;
import org.pddls.repository.SkillEntry;
import org.pddls.repository.SkillFilter;
import org.pddls.repository.SkillRepository;

/**
 * The repository endpoints: {@code GET /skills} and {@code GET /skills/{iri}} (the listing of {@code pddls repo
 * list --format json}), {@code POST /domains} and {@code DELETE /domains/{name}} ({@code pddls repo add} and
 * {@code pddls repo remove}, one document per request). Writes are serialized, and before a write is answered
 * the workers rebuild their warm state for the new content (every worker checks the version before its next
 * task in any case).
 */
final class RepositoryEndpoints {

  /** The body's media type: the extension the repository reads it by, and the others its name may have. */
  private static final Map<String, List<String>> EXTENSIONS = Map.ofEntries(
      Map.entry("text/plain", List.of("pddls", "pddl")),
      Map.entry("application/json", List.of("json")),
      Map.entry("application/ld+json", List.of("jsonld")),
      Map.entry("text/turtle", List.of("ttl")),
      Map.entry("application/n-triples", List.of("nt")),
      Map.entry("application/rdf+xml", List.of("rdf", "owl", "xml")),
      Map.entry("application/owl+xml", List.of("owx", "owl")),
      Map.entry("text/owl-functional", List.of("ofn", "owl")),
      Map.entry("text/owl-manchester", List.of("omn")));
  private static final Pattern FILE_NAME = Pattern.compile("[A-Za-z0-9][A-Za-z0-9._-]{0,127}");
  private static final Pattern PUBLISHER = Pattern.compile("[A-Za-z][A-Za-z0-9+.-]*:\\S+");
  private static final Pattern DOMAIN_NAME =
      Pattern.compile("\\(\\s*define\\s*\\(\\s*domain\\s+([A-Za-z][A-Za-z0-9_-]{0,100})\\s*\\)",
          Pattern.CASE_INSENSITIVE);

  private final Optional<SkillRepository> repository;
  private final boolean writable;
  private final WorkerPool pool;
  private final Duration refreshWithin;
  private final Object writes = new Object();

  RepositoryEndpoints(Optional<SkillRepository> repository, boolean writable, WorkerPool pool,
      Duration refreshWithin) {
    this.repository = repository;
    this.writable = writable;
    this.pool = pool;
    this.refreshWithin = refreshWithin;
  }

  /**
   * {@code GET /skills[?adds=IRI][&publisher=IRI]}: the listing, filtered as {@code --adds} and {@code
   * --publisher} filter it.
   */
  Answer list(HttpServletRequest req) {
    if (repository.isEmpty()) {
      return noRepository();
    }
    return new Answer(200, RepositoryListing.of(repository.get(),
        new SkillFilter(req.getParameter("adds"), req.getParameter("publisher"))));
  }

  /** {@code GET /skills/{iri}}: the skill's entry of the listing; 404 for an IRI no skill has. */
  Answer skill(String encodedIri) {
    if (repository.isEmpty()) {
      return noRepository();
    }
    String iri = decode(encodedIri);
    for (SkillEntry s : repository.get().skills(new SkillFilter(null, null))) {
      if (s.iri().equals(iri)) {
        return new Answer(200, RepositoryListing.skill(s));
      }
    }
    return Answer.error(404, "invalid", "repo-no-such-skill", "no skill of the repository has the IRI " + iri);
  }

  /**
   * {@code POST /domains[?file=NAME][&publisher=IRI]}: one domain or knowledge document added as {@code pddls
   * repo add} adds a file; 201 with what changed, 200 when it was there already, 422 with the diagnostics and
   * nothing written.
   */
  Answer add(HttpServletRequest req, long maxBody) throws IOException {
    // Read first, so that a refusal leaves the connection usable (see Http.discard).
    Object read = Http.readBytes(req, maxBody);
    if (read instanceof Answer tooLarge) {
      return tooLarge;
    }
    byte[] bytes = ((ByteArrayOutputStream) read).toByteArray();
    Optional<Answer> refused = refuseWrite();
    if (refused.isPresent()) {
      return refused.get();
    }
    String media = Http.mediaType(req);
    List<String> extensions = EXTENSIONS.get(media);
    if (extensions == null) {
      return Answer.error(415, "invalid", "unsupported-media-type", "send one domain as text/plain (PDDLS, PDDL),"
          + " application/json (PDDL-JSON) or application/ld+json, or knowledge as " + String.join(", ",
              EXTENSIONS.keySet().stream().filter(m -> !m.equals("text/plain") && !m.contains("json")).sorted()
                  .toList()) + " (not '" + media + "')");
    }
    String publisher = req.getParameter("publisher");
    if (publisher != null && !PUBLISHER.matcher(publisher).matches()) {
      return Answer.error(400, "invalid", "bad-publisher", "not an absolute IRI: " + publisher);
    }
    String file = req.getParameter("file");
    if (file != null && (!FILE_NAME.matcher(file).matches() || !extensions.contains(extension(file)))) {
      return Answer.error(400, "invalid", "bad-file-name", "file is a plain file name ending in ."
          + String.join(" or .", extensions) + " for " + media + ": " + file);
    }
    String name = file != null ? file : defaultName(media, extensions.get(0), bytes);
    Path folder = Files.createTempDirectory("pddls-domains-");
    Path written = folder.resolve(name);
    try {
      Files.write(written, bytes);
      Diagnostics diagnostics = new Diagnostics();
      AddResult result;
      synchronized (writes) {
        try {
          result = repository.get().add(List.of(written), publisher, diagnostics);
        } catch (InputException e) {
          return Answer.invalid(renamed(diagnostics.with(e), written, name));
        }
        refreshWorkers();
      }
      boolean changed = !result.added().isEmpty() || !result.replaced().isEmpty() || !result.knowledge().isEmpty();
      return new Answer(changed ? 201 : 200, Jsons.object()
          .add("status", changed ? "added" : "unchanged")
          .add("added", domains(result.added())).add("replaced", domains(result.replaced()))
          .add("unchanged", Jsons.array(result.unchanged().stream()
              .map(u -> u.equals(written.toString()) ? name : u).toList()))
          .add("knowledge", RepositoryListing.json(List.of(), result.knowledge()).getJsonArray("knowledge"))
          .add("triples", result.triples())
          .add("warnings", Diagnostics.toJson(renamed(diagnostics.warnings(), written, name))).build());
    } finally {
      Files.deleteIfExists(written);
      Files.deleteIfExists(folder);
    }
  }

  /**
   * {@code DELETE /domains/{name}}: {@code pddls repo remove NAME} (a domain by name, IRI or graph IRI, or a
   * knowledge graph by file name or graph IRI); 404 when nothing has the name, 409 when it names domains of
   * several publishers.
   */
  Answer remove(String encodedName) {
    Optional<Answer> refused = refuseWrite();
    if (refused.isPresent()) {
      return refused.get();
    }
    String name = decode(encodedName);
    List<String> removed;
    synchronized (writes) {
      try {
        removed = repository.get().remove(name);
      } catch (RepositoryException e) {
        return new Answer(e.code().equals("repo-ambiguous") ? 409 : 422, Answer.invalid(e.diagnostics()).body());
      }
      if (!removed.isEmpty()) {
        refreshWorkers();
      }
    }
    if (removed.isEmpty()) {
      return Answer.error(404, "invalid", "repo-nothing-removed",
          "no domain or knowledge graph of the repository has the name or IRI " + name);
    }
    return new Answer(200, Jsons.object().add("status", "removed")
        .add("removed", Jsons.array(removed)).build());
  }

  private Optional<Answer> refuseWrite() {
    if (repository.isEmpty()) {
      return Optional.of(noRepository());
    }
    if (!writable) {
      return Optional.of(Answer.error(403, "invalid", "repo-writes-disabled",
          "this server takes no repository writes: start it with --token-file (writes need the bearer token)"));
    }
    return Optional.empty();
  }

  private static Answer noRepository() {
    return Answer.error(404, "invalid", "no-repository",
        "this server has no skill repository: start it with pddls serve --repo DIR|URL");
  }

  /**
   * One task per worker through the queue: a worker rebuilds its warm state for the new version before it runs
   * a task, so once these are done the workers that took them are warm for the new content. Others (busy with a
   * long request) rebuild before their next task; a full queue leaves it to that check too.
   */
  private void refreshWorkers() {
    List<Task> refreshes = new ArrayList<>();
    for (int i = 0; i < pool.workers(); i++) {
      Task t = new Task(refreshWithin, (warm, call) -> new Answer(200, JsonObject.EMPTY_JSON_OBJECT));
      if (pool.offer(t)) {
        refreshes.add(t);
      }
    }
    long until = System.nanoTime() + refreshWithin.toNanos();
    for (Task t : refreshes) {
      try {
        t.answer().get(Math.max(0, until - System.nanoTime()), TimeUnit.NANOSECONDS);
      } catch (TimeoutException e) {
        pool.withdraw(t);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        return;
      } catch (java.util.concurrent.ExecutionException e) {
        // A refresh task only answers; nothing can fail in it.
      }
    }
  }

  private static JsonArrayBuilder domains(List<DomainEntry> entries) {
    JsonArrayBuilder a = Jsons.array();
    for (DomainEntry d : entries) {
      a.add(Jsons.object().add("name", d.name()).add("iri", d.iri() == null ? "" : d.iri())
          .add("publisher", d.publisher()).add("version", d.version()).add("graph", d.graph())
          .add("file", d.fileName()).add("sha256", d.sha256()));
    }
    return a;
  }

  /** The diagnostics as of the document the client sent: its name, not the temporary file's. */
  private static List<Diagnostic> renamed(List<Diagnostic> diagnostics, Path written, String name) {
    String path = written.toString();
    return diagnostics.stream().map(d -> {
      SourceSpan s = d.span();
      String file = s.file().equals(path) ? name : s.file();
      return new Diagnostic(d.severity(), new SourceSpan(file, s.line(), s.column(), s.endLine(), s.endColumn()),
          d.code(), d.message().replace(path, name), d.hint().replace(path, name));
    }).toList();
  }

  /** A domain's own name for PDDLS text, else the kind and the first digits of the content's SHA-256. */
  private static String defaultName(String media, String extension, byte[] bytes) {
    if (media.equals("text/plain")) {
      Matcher m = DOMAIN_NAME.matcher(new String(bytes, StandardCharsets.UTF_8));
      if (m.find()) {
        return m.group(1) + "." + extension;
      }
    }
    String kind = media.equals("text/plain") || media.equals("application/json") ? "domain" : "knowledge";
    return kind + "-" + sha256(bytes).substring(0, 12) + "." + extension;
  }

  private static String sha256(byte[] bytes) {
    try {
      return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
    } catch (NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }

  private static String extension(String file) {
    int dot = file.lastIndexOf('.');
    return dot < 0 ? "" : file.substring(dot + 1).toLowerCase(java.util.Locale.ROOT);
  }

  /** A path segment's percent-encoding undone ({@code +} stays a plus: it is a path, not a form). */
  static String decode(String segment) {
    try {
      return URLDecoder.decode(segment.replace("+", "%2B"), StandardCharsets.UTF_8);
    } catch (IllegalArgumentException e) {
      return segment;
    }
  }
}
