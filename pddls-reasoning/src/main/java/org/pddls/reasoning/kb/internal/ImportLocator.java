package org.pddls.reasoning.kb.internal;

import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.SourceSpan;
import org.pddls.jena.context.ContextException;
import org.pddls.jena.context.Catalog;
import org.pddls.jena.context.RemotePrefix;
import org.pddls.reasoning.kb.KnowledgeException;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.kb.KnowledgeSettings;

/**
 * Finds the document of an {@code owl:imports} IRI: the catalog first, then the import folders, then — only
 * under an allowed prefix — the network (no redirects, a timeout, a size cap). Anything else is refused.
 */
final class ImportLocator {

  /** The outcome: the document, or why there is none. */
  record Located(DocumentInput input, String refusal) {}

  private final KnowledgeSettings settings;
  private final Catalog catalog;

  ImportLocator(KnowledgeSettings settings) {
    this.settings = settings;
    this.catalog = readCatalog(settings.catalog());
  }

  private static Catalog readCatalog(Path file) {
    if (file == null) {
      return Catalog.empty();
    }
    try {
      return Catalog.read(file);
    } catch (ContextException e) {
      throw new KnowledgeException(e.diagnostics());
    }
  }

  Located locate(String iri) {
    Optional<Path> mapped = catalog.lookup(iri);
    if (mapped.isPresent()) {
      Path target = mapped.get();
      // A catalog vouches only for files inside its own folder; a file: IRI, an absolute path or a path
      // leading upwards reaches the file system elsewhere, which only an import folder may allow.
      if (!catalog.vouchesFor(target) && !underImportFolder(target)) {
        return new Located(null, "the catalog maps <" + iri + "> to " + target
            + ", outside the catalog's folder and outside every import folder");
      }
      return local(iri, target, "catalog entry for <" + iri + "> names a missing file " + target);
    }
    for (Path folder : settings.importFolders()) {
      Optional<Path> hit = inFolder(folder, iri);
      if (hit.isPresent()) {
        return local(iri, hit.get(), "");
      }
    }
    for (String prefix : settings.remoteImportPrefixes()) {
      // Compared by scheme, host, port and path segments, never as strings (user information refused).
      boolean web = iri.startsWith("http://") || iri.startsWith("https://");
      if (web && RemotePrefix.parse(prefix).map(p -> p.admits(iri)).orElse(false)) {
        return fetch(iri);
      }
    }
    return new Located(null, "no catalog entry or import folder has <" + iri + ">, and it is not under an allowed remote prefix");
  }

  private boolean underImportFolder(Path target) {
    Path normal = target.toAbsolutePath().normalize();
    return settings.importFolders().stream().anyMatch(f -> normal.startsWith(f.toAbsolutePath().normalize()));
  }

  private static Located local(String iri, Path file, String missing) {
    try {
      byte[] bytes = Files.readAllBytes(file);
      return new Located(new DocumentInput(file.toString(), file, bytes, null, file.toUri().toString(), iri), null);
    } catch (IOException e) {
      return new Located(null, missing.isEmpty() ? "cannot read " + file + ": " + e.getMessage() : missing);
    }
  }

  /** {@code http://ex.org/onto/kitchen}, {@code .../kitchen#}, {@code .../kitchen.owl} → {@code kitchen.EXT}. */
  static Optional<Path> inFolder(Path folder, String iri) {
    String s = iri;
    while (s.endsWith("#") || s.endsWith("/")) {
      s = s.substring(0, s.length() - 1);
    }
    String name = s.substring(Math.max(s.lastIndexOf('/'), s.lastIndexOf(':')) + 1);
    if (name.isEmpty() || name.equals("..") || name.equals(".")) {
      return Optional.empty();
    }
    Path exact = folder.resolve(name).normalize();
    if (exact.startsWith(folder) && Files.isRegularFile(exact)) {
      return Optional.of(exact);
    }
    String stem = name.contains(".") ? name.substring(0, name.lastIndexOf('.')) : name;
    for (KnowledgeFormat f : KnowledgeFormat.values()) {
      for (String ext : f.extensions()) {
        Path p = folder.resolve(stem + "." + ext).normalize();
        if (p.startsWith(folder) && Files.isRegularFile(p)) {
          return Optional.of(p);
        }
      }
    }
    Path owl = folder.resolve(stem + ".owl").normalize();
    return owl.startsWith(folder) && Files.isRegularFile(owl) ? Optional.of(owl) : Optional.empty();
  }

  private Located fetch(String iri) {
    HttpClient client =
        HttpClient.newBuilder()
            .followRedirects(HttpClient.Redirect.NEVER)
            .connectTimeout(settings.remoteTimeout())
            .build();
    HttpRequest request =
        HttpRequest.newBuilder(URI.create(iri))
            .timeout(settings.remoteTimeout())
            .header("Accept", "text/turtle, application/rdf+xml;q=0.9, application/n-triples;q=0.8, application/ld+json;q=0.7, text/owl-functional;q=0.6")
            .GET()
            .build();
    try {
      HttpResponse<InputStream> response = client.send(request, HttpResponse.BodyHandlers.ofInputStream());
      try (InputStream body = response.body()) {
        if (response.statusCode() != 200) {
          return new Located(null, "fetching <" + iri + "> gave HTTP " + response.statusCode());
        }
        byte[] bytes = body.readNBytes((int) Math.min(Integer.MAX_VALUE - 8, settings.maxRemoteBytes() + 1));
        if (bytes.length > settings.maxRemoteBytes()) {
          return new Located(null, "<" + iri + "> is larger than " + settings.maxRemoteBytes() + " bytes");
        }
        return new Located(new DocumentInput(iri, null, bytes, null, iri, iri), null);
      }
    } catch (IOException | IllegalArgumentException e) {
      return new Located(null, "cannot fetch <" + iri + ">: " + e.getMessage());
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      return new Located(null, "interrupted while fetching <" + iri + ">");
    }
  }

  static Diagnostic refused(String source, String iri, String why) {
    return Diagnostic.error(
        SourceSpan.at(source, 0, 0),
        "import-unresolved",
        "owl:imports <" + iri + ">: " + why,
        "map it in a catalog-v001.xml, put it in an import folder, or allow its prefix for remote loading");
  }
}
