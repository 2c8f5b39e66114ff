package org.pddls.jena.context.internal;

import com.apicatalog.jsonld.JsonLdError;
import com.apicatalog.jsonld.JsonLdErrorCode;
import com.apicatalog.jsonld.document.Document;
import com.apicatalog.jsonld.document.JsonDocument;
import com.apicatalog.jsonld.http.media.MediaType;
import com.apicatalog.jsonld.loader.DocumentLoader;
import com.apicatalog.jsonld.loader.DocumentLoaderOptions;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;
import org.pddls.jena.context.Catalog;
import org.pddls.jena.context.ContextSettings;
import org.pddls.jena.context.RemotePrefix;
import org.pddls.jena.json.JsonNesting;

/**
 * The only way context documents are read: Titanium gets this loader, and so does Jena's JSON-LD reader.
 * Denies by default. In order: the catalog (IRI to local file), {@code file:} under an allowed folder, https
 * under an allowed remote prefix (no redirects, timeout, size cap). Everything else, http included, is
 * refused. Results are cached per loader, so a document is read once per resolution.
 */
public final class GuardedDocumentLoader implements DocumentLoader {

  private final ContextSettings settings;
  private final Catalog catalog;
  private final HttpsFetcher https;
  private final Map<String, LoadResult> cache = new ConcurrentHashMap<>();
  private final AtomicInteger remoteRequests = new AtomicInteger();
  private final List<RemotePrefix> remotePrefixes;

  public GuardedDocumentLoader(ContextSettings settings, Catalog catalog) {
    this.settings = settings;
    this.catalog = catalog;
    this.https = new HttpsFetcher(settings.timeout(), settings.maxDocumentBytes(), settings.sslContext());
    this.remotePrefixes = settings.remotePrefixes().stream()
        .map(RemotePrefix::parse).flatMap(Optional::stream).toList();
  }

  @Override
  public Document loadDocument(URI url, DocumentLoaderOptions options) throws JsonLdError {
    LoadResult r = load(url.toString());
    if (!r.isOk()) {
      throw new JsonLdError(JsonLdErrorCode.LOADING_DOCUMENT_FAILED, url + ": " + r.failure());
    }
    return r.document();
  }

  public LoadResult load(String iri) {
    return cache.computeIfAbsent(iri, this::loadUncached);
  }

  /** How many remote fetches were attempted (tests prove it stays zero by default). */
  public int remoteRequests() {
    return remoteRequests.get();
  }

  private LoadResult loadUncached(String iri) {
    Optional<Path> mapped = catalog.lookup(iri);
    if (mapped.isPresent()) {
      Path target = mapped.get();
      if (catalog.vouchesFor(target) || underAllowedFolder(target)) {
        return readFile(target, iri);
      }
      return LoadResult.refused(
          "the catalog maps it to " + target + ", outside the catalog's folder (or as a file: IRI), and that"
              + " file is outside the allowed folders",
          "allow its folder (--allow-folder DIR; ContextSettings.allowFolder), or move it beside the catalog");
    }
    URI uri;
    try {
      uri = new URI(iri);
    } catch (Exception e) {
      return LoadResult.refused("not a valid IRI for a context document", "");
    }
    String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase();
    switch (scheme) {
      case "file":
        return loadFile(uri, iri);
      case "https":
        return loadHttps(uri, iri);
      case "http":
        return LoadResult.refused(
            "http is never fetched (https only)",
            allowed(iri)
                ? "use the https IRI, or map the IRI to a local file in the catalog"
                : "map the IRI to a local file in the catalog");
      default:
        return LoadResult.refused(
            "no catalog entry for this IRI",
            "map it to a local file in the catalog (catalog-v001.xml)");
    }
  }

  private LoadResult loadFile(URI uri, String iri) {
    Path path;
    try {
      path = Path.of(uri).toAbsolutePath().normalize();
    } catch (IllegalArgumentException e) {
      return LoadResult.refused("not a local file IRI", "");
    }
    Path real;
    try {
      real = path.toRealPath();
    } catch (NoSuchFileException e) {
      return LoadResult.refused("no such file " + path, "");
    } catch (IOException e) {
      return LoadResult.refused("cannot read " + path + ": " + e.getMessage(), "");
    }
    if (underAllowedFolder(real)) {
      return readFile(real, iri);
    }
    return LoadResult.refused(
        "file " + path + " is outside the allowed folders",
        "allow its folder (--allow-folder DIR; ContextSettings.allowFolder)");
  }

  /** Whether {@code file}, symbolic links followed, is in a folder of {@link ContextSettings#folders()}. */
  private boolean underAllowedFolder(Path file) {
    Path real;
    try {
      real = file.toRealPath();
    } catch (IOException e) {
      return false;
    }
    for (Path folder : settings.folders()) {
      try {
        if (real.startsWith(folder.toRealPath())) {
          return true;
        }
      } catch (IOException e) {
        // A folder that does not exist allows nothing.
      }
    }
    return false;
  }

  private LoadResult loadHttps(URI uri, String iri) {
    if (!allowed(iri)) {
      return LoadResult.refused(
          remotePrefixes.isEmpty() ? "remote loading is off for this IRI"
              : "the IRI is not under an allowed remote prefix (compared by scheme, host, port and path;"
                  + " user information is never admitted)",
          "map the IRI to a local file in the catalog, or allow it with --allow-remote IRI-prefix");
    }
    remoteRequests.incrementAndGet();
    try {
      return parse(https.get(uri), iri);
    } catch (IOException e) {
      return LoadResult.refused("fetching failed: "
          + (e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage()), "");
    }
  }

  private boolean allowed(String iri) {
    return remotePrefixes.stream().anyMatch(p -> p.admits(iri));
  }

  private LoadResult readFile(Path file, String iri) {
    if (Files.exists(file) && !Files.isRegularFile(file)) {
      return LoadResult.refused(file + " is not a regular file (a device, a FIFO or a socket)", "");
    }
    try (InputStream in = Files.newInputStream(file)) {
      return parse(Bounded.read(in, settings.maxDocumentBytes()), iri);
    } catch (NoSuchFileException e) {
      return LoadResult.refused("no such file " + file, "");
    } catch (IOException e) {
      return LoadResult.refused("cannot read " + file + ": " + e.getMessage(), "");
    }
  }

  /** The deepest JSON nesting of a context document read (as PDDL-JSON's). */
  private static final int MAX_NESTING = JsonNesting.MAX_DEPTH;

  private static LoadResult parse(byte[] content, String iri) {
    int[] tooDeep = JsonNesting.firstTooDeep(content, MAX_NESTING);
    if (tooDeep != null) {
      return LoadResult.refused("the document nests deeper than " + MAX_NESTING + " levels (at line " + tooDeep[0]
          + ", column " + tooDeep[1] + ")", "flatten the context (fewer nested scoped contexts)");
    }
    try {
      JsonDocument doc = JsonDocument.of(MediaType.JSON_LD, new ByteArrayInputStream(content));
      // Relative references inside the document resolve against the IRI it was asked for.
      doc.setDocumentUrl(URI.create(iri));
      return LoadResult.ok(doc);
    } catch (JsonLdError e) {
      return LoadResult.refused("not a JSON document: " + e.getMessage(), "");
    }
  }
}
