<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.pddls</groupId>
    <artifactId>pddls-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <!-- The product's main job: PDDLS domains and problems plus knowledge in, plain PDDL out. -->
  <artifactId>pddls-resolver</artifactId>
  <name>PDDLS resolver</name>
  <description>The PDDLS resolver: facts and types entailed by the knowledge added to the problem, symbols unified by IRI, vendors' domains merged.</description>

  <dependencies>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-jena</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-reasoning</artifactId>
    </dependency>
    <dependency>
      <groupId>org.apache.jena</groupId>
      <artifactId>jena-arq</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.apache.jena</groupId>
      <artifactId>jena-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter-api</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter-params</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.glassfish</groupId>
      <artifactId>jakarta.json</artifactId>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- The JSON-LD processors of the conformance test (Titanium, pyld, rdflib, jsonld.js). -->
      <groupId>org.pddls</groupId>
      <artifactId>pddls-jena</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <!-- Test fixtures (inputs, generated knowledge) shared with the benchmarks' timing classes. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
