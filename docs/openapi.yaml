openapi: 3.1.0
# The REST API of `studio serve`, for programs that generate their clients from it (Unity,
# Orchestra, scripts). docs/api.md is the guide; this file is the contract. The server tests
# check every answer they get against it, and that every route the server has is here
# (tests/api). A running server gives this file at GET /api/v1/openapi.yaml.
info:
  title: Swarm Mission Studio
  version: 0.1.0
  summary: Arenas, demonstrations, simulations and design jobs for e-puck swarms.
  description: |
    Arenas (the JSON documents of docs/formats.md section 1) with their floor patches, spawn
    areas, obstacles, lights and demonstrations; off-screen pictures of them; simulations; and
    design jobs (Demonstration-Cho, AutoMoDe-Chocolate, EvoStick) whose progress also streams
    on the WebSocket port that GET /api/v1/info gives (docs/api.md, "WebSocket").

    Every change of an arena says which revision it was made against (`If-Match: "7"` or
    `?revision=7`); a change made against an older revision is refused with 409. Every failure
    is a JSON `Error` whose status says whose fault it is: 4xx for the request, 5xx only for
    the server's own faults (the disk is full, the store is locked).
  license:
    name: Proprietary (the studio's own)
    identifier: LicenseRef-Swarm-Mission-Studio
servers:
  - url: http://127.0.0.1:8080
    description: studio serve on its default address
security:
  - {}
  - bearer: []
  - token: []
tags:
  - name: server
    description: What the server is and offers.
  - name: arenas
    description: Arena documents, their revisions, files and builds.
  - name: elements
    description: Patches, spawn areas, obstacles, lights and demonstrations of an arena.
  - name: pictures
    description: PNG pictures drawn off-screen.
  - name: simulation
    description: Runs of a controller.
  - name: jobs
    description: Design jobs.

paths:
  /api/v1/info:
    get:
      tags: [server]
      operationId: getInfo
      summary: The server, its WebSocket port, missions, grammar, limits and routes
      responses:
        '200':
          description: What the server is and offers.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Info'}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /api/v1/openapi.yaml:
    get:
      tags: [server]
      operationId: getOpenApi
      summary: This description of the API
      responses:
        '200':
          description: The OpenAPI 3.1 description the server was built with.
          content:
            application/yaml:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /api/v1/presets:
    get:
      tags: [server]
      operationId: listPresets
      summary: The mission presets an arena can be created from
      responses:
        '200':
          description: Every preset, by key.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/PresetList'}
              example: {presets: [{key: aac, title: AAC -- aggregation with ambient cues (thesis 7.1)}]}
        '401': {$ref: '#/components/responses/Unauthorized'}

  /api/v1/arenas:
    get:
      tags: [arenas]
      operationId: listArenas
      summary: Every arena, newest first
      responses:
        '200':
          description: The arenas.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ArenaList'}
        '401': {$ref: '#/components/responses/Unauthorized'}
    post:
      tags: [arenas]
      operationId: createArena
      summary: Create an arena (empty, from a preset, or from a document)
      parameters:
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: false
        content:
          application/json:
            schema: {$ref: '#/components/schemas/ArenaCreation'}
            examples:
              preset: {value: {preset: aac}}
              empty: {value: {}}
              renamed: {value: {preset: sac, name: my shelter}}
      responses:
        '201':
          description: The new arena, at revision 1.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ArenaView'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/import:
    post:
      tags: [arenas]
      operationId: importArena
      summary: Create an arena from an .argos file or a JSON document
      parameters:
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: true
        description: An .argos file (its first character is `<`) or an arena document.
        content:
          application/xml:
            schema: {type: string}
          application/json:
            schema: {$ref: '#/components/schemas/Arena'}
      responses:
        '201':
          description: The imported arena, at revision 1.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ArenaView'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/arenas/{arena_id}:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
    get:
      tags: [arenas]
      operationId: getArena
      summary: An arena at its latest revision
      responses:
        '200':
          description: The arena.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ArenaView'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
    put:
      tags: [arenas]
      operationId: replaceArena
      summary: Replace an arena's document
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/Arena'}
      responses:
        '200': {$ref: '#/components/responses/ChangedArena'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}
    patch:
      tags: [arenas]
      operationId: patchArena
      summary: Apply a JSON merge patch (RFC 7386) to an arena's document
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: true
        content:
          application/merge-patch+json:
            schema: {type: object}
            example: {mission: {robots: 20, length_s: 120}}
      responses:
        '200': {$ref: '#/components/responses/ChangedArena'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}
    delete:
      tags: [arenas]
      operationId: deleteArena
      summary: Delete an arena and its revisions (jobs keep their own copy)
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      responses:
        '200':
          description: The arena is gone.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Deleted'}
              example: {id: 2, deleted: true}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/arenas/{arena_id}/revisions:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
    get:
      tags: [arenas]
      operationId: listRevisions
      summary: Every revision of an arena
      responses:
        '200':
          description: The revisions, oldest first.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/RevisionList'}
              example: {id: 1, revisions: [{revision: 1, change: created from preset aac, created_at: '2026-12-17T14:21:10.907Z'}]}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /api/v1/arenas/{arena_id}/revisions/{revision}:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
      - name: revision
        in: path
        required: true
        description: A revision number, 1 for the arena as created.
        schema: {type: integer, minimum: 1}
    get:
      tags: [arenas]
      operationId: getRevision
      summary: An arena as it was at a revision
      responses:
        '200':
          description: The arena at that revision.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ArenaView'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /api/v1/arenas/{arena_id}/export.argos:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
    get:
      tags: [arenas]
      operationId: exportArgos
      summary: The .argos file ARGoS3 + AutoMoDe runs, demonstrations included
      parameters:
        - name: fsm_config
          in: query
          required: false
          description: A controller written into the file (AutoMoDe's --fsm-config text).
          schema: {type: string}
          example: --nstates 1 --s0 0 --rwm0 50
      responses:
        '200':
          description: The .argos file.
          headers:
            Content-Disposition: {$ref: '#/components/headers/Attachment'}
          content:
            application/xml:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '422': {$ref: '#/components/responses/Unprocessable'}
  /api/v1/arenas/{arena_id}/export.json:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
    get:
      tags: [arenas]
      operationId: exportJson
      summary: The stored arena document, as a file
      responses:
        '200':
          description: The document (docs/formats.md section 1).
          headers:
            Content-Disposition: {$ref: '#/components/headers/Attachment'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Arena'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /api/v1/arenas/{arena_id}/builds:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
    post:
      tags: [arenas]
      operationId: buildArena
      summary: Store the arena's .argos file under a name ("Build"), replacing a build of that name
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [name]
              properties:
                name:
                  type: string
                  description: 1 to 100 letters, digits, `_ - .`, not starting with `.`; a trailing `.argos` is dropped.
            example: {name: my_arena}
      responses:
        '201':
          description: The build.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Build'}
              example: {name: my_arena, arena_id: 1, revision: 4, created_at: '2026-12-17T14:21:20.729Z', url: /api/v1/builds/my_arena.argos, bytes: 10120}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/builds:
    get:
      tags: [arenas]
      operationId: listBuilds
      summary: The stored builds
      responses:
        '200':
          description: Every build.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/BuildList'}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /api/v1/builds/{name}.argos:
    parameters:
      - name: name
        in: path
        required: true
        description: The build's name.
        schema: {type: string, pattern: '^[A-Za-z0-9_.-]+$'}
    get:
      tags: [arenas]
      operationId: getBuild
      summary: A stored build's .argos file
      responses:
        '200':
          description: The .argos file as it was built.
          headers:
            Content-Disposition: {$ref: '#/components/headers/Attachment'}
          content:
            application/xml:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}

  /api/v1/arenas/{arena_id}/{collection}:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
      - $ref: '#/components/parameters/Collection'
    post:
      tags: [elements]
      operationId: addElement
      summary: Add an element to one of the arena's collections (the server gives its id)
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/Element'}
            examples:
              patch: {value: {kind: disk, center: [0.5, 0], diameter: 0.3, color: black}}
              demonstration: {value: {name: on the black disc, robots: [{position: [0, 0.6], heading_deg: 0}]}}
      responses:
        '201':
          description: The arena with the element added; `element` is the new element, with its id.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ArenaViewWithElement'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/arenas/{arena_id}/{collection}/{element_id}:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
      - $ref: '#/components/parameters/Collection'
      - name: element_id
        in: path
        required: true
        description: The element's id (unique within the arena, never reused).
        schema: {type: integer, minimum: 0}
    put:
      tags: [elements]
      operationId: replaceElement
      summary: Replace an element
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/Element'}
      responses:
        '200': {$ref: '#/components/responses/ChangedArenaWithElement'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}
    patch:
      tags: [elements]
      operationId: patchElement
      summary: Merge-patch an element
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      requestBody:
        required: true
        content:
          application/merge-patch+json:
            schema: {type: object}
            example: {center: [0.4, 0.1]}
      responses:
        '200': {$ref: '#/components/responses/ChangedArenaWithElement'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}
    delete:
      tags: [elements]
      operationId: deleteElement
      summary: Delete an element
      parameters:
        - $ref: '#/components/parameters/IfMatch'
        - $ref: '#/components/parameters/Revision'
        - $ref: '#/components/parameters/ClientId'
      responses:
        '200': {$ref: '#/components/responses/ChangedArena'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/StaleRevision'}
        '428': {$ref: '#/components/responses/RevisionRequired'}
        '500': {$ref: '#/components/responses/ServerFault'}

  /api/v1/arenas/{arena_id}/snapshot.png:
    parameters:
      - $ref: '#/components/parameters/ArenaId'
    get:
      tags: [pictures]
      operationId: arenaSnapshot
      summary: The arena drawn to scale
      parameters:
        - $ref: '#/components/parameters/Width'
        - $ref: '#/components/parameters/Height'
        - name: demo
          in: query
          required: false
          description: The K-th demonstration (1 = the first); 0 or absent draws the hand-placed robots.
          schema: {type: integer, minimum: 0}
        - name: ids
          in: query
          required: false
          description: 1 numbers the robots.
          schema: {type: string, enum: ['0', '1', 'true', 'false']}
        - name: revision
          in: query
          required: false
          description: Draw an earlier revision (0 or absent, the latest).
          schema: {type: integer, minimum: 0}
      responses:
        '200': {$ref: '#/components/responses/Png'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/jobs/{job_id}/tplot.png:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [pictures]
      operationId: jobTplot
      summary: "A job's curve (Demonstration-Cho, t per iteration; the others, the best estimated score; an experiment, each Demonstration-Cho design's t-curve)"
      parameters:
        - $ref: '#/components/parameters/Width'
        - $ref: '#/components/parameters/Height'
        - name: x
          in: query
          required: false
          description: What the x axis counts.
          schema: {type: string, enum: [iterations, simulations], default: iterations}
      responses:
        '200': {$ref: '#/components/responses/Png'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/jobs/{job_id}/boxplot.png:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [pictures]
      operationId: jobBoxplot
      summary: "An experiment job's notched box plots of its designs' scores per method (those finished so far), as studio render-boxplot draws its experiment.json"
      parameters:
        - $ref: '#/components/parameters/Width'
        - $ref: '#/components/parameters/Height'
      responses:
        '200': {$ref: '#/components/responses/Png'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/jobs/{job_id}/fsm.png:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [pictures]
      operationId: jobFsm
      summary: A job's best PFSM so far, as a diagram
      parameters:
        - name: simplify
          in: query
          required: false
          description: "1: the PFSM as `studio simplify` leaves it for the job's arena (states and transitions that cannot play a part there removed)."
          schema: {type: string, enum: ['0', '1', 'true', 'false']}
        - name: usage
          in: query
          required: false
          description: "1: each state filled by its share of the robot-ticks and each transition drawn as wide as it fired, over `runs` runs in the job's arena (seeds 1 ..)."
          schema: {type: string, enum: ['0', '1', 'true', 'false']}
        - name: runs
          in: query
          required: false
          description: The runs `usage` counts.
          schema: {type: integer, minimum: 1, maximum: 100, default: 10}
        - $ref: '#/components/parameters/Width'
        - $ref: '#/components/parameters/Height'
      responses:
        '200': {$ref: '#/components/responses/Png'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}

  /api/v1/jobs/{job_id}/reward.png:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [pictures]
      operationId: jobReward
      summary: Where a Demonstration-Cho job's learned reward wants one more robot
      description: >-
        The reward map of an iteration (docs/design.md, "The reward map"): over 2 cm cells of the
        floor, the mean reward change of moving each demonstration robot there, in a diverging
        colour map centred on 0, with the weights per feature group. 409 before the first
        iteration, 422 `not_demo_cho` for a job of another method.
      parameters:
        - name: iteration
          in: query
          required: false
          description: "The iteration whose reward w_i to draw (absent: the best design's)."
          schema: {type: integer, minimum: 0}
        - name: demo
          in: query
          required: false
          description: The demonstration whose robots are drawn (1 = the first).
          schema: {type: integer, minimum: 1, default: 1}
        - $ref: '#/components/parameters/Width'
        - $ref: '#/components/parameters/Height'
      responses:
        '200': {$ref: '#/components/responses/Png'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}

  /api/v1/simulate:
    post:
      tags: [simulation]
      operationId: simulate
      summary: Run a controller in an arena and answer when the runs are done
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SimulateRequest'}
            example: {arena_id: 1, fsm_config: --nstates 1 --s0 0 --rwm0 50, seed: 3, runs: 2, length_s: 60, robots: 20}
      responses:
        '200':
          description: The runs (`studio simulate --json`, docs/formats.md section 4).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/SimulateResult'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}

  /api/v1/assess:
    post:
      tags: [simulation]
      operationId: assess
      summary: Score a controller in the design model and in pseudo-realities, and answer with the drop
      description: >-
        The same seeds in the design model and in each of `realities` pseudo-realities drawn from the
        reality model (docs/reality.md); synchronous, within the simulation limits: (realities + 1) x
        runs may be at most ten times the simulate runs limit.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/AssessRequest'}
            example: {arena_id: 1, fsm_config: --nstates 1 --s0 0 --rwm0 50, realities: 10, runs: 10, seed: 1}
      responses:
        '200':
          description: The assessment (`studio assess --json`).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Assessment'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}

  /api/v1/assessments:
    post:
      tags: [simulation]
      operationId: startAssessment
      summary: Assess a controller as a job whose progress is streamed
      description: >-
        The request of POST /api/v1/assess, checked at once (422 at the field), then run on a thread of
        its own: (realities + 1) x runs may be at most a hundred times the simulate runs limit. Its
        progress goes out on the WebSocket topic `assessment:ID` (`assessment.progress` messages with
        `used` and `planned`, then one `assessment.status` with the view); a subscriber first hears the
        view. Assessments are kept in memory, the newest 100 ended ones until the server stops.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/AssessRequest'}
      responses:
        '202':
          description: The assessment, running.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/AssessmentJob'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
        '503':
          description: Two assessments are running already (`busy`).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /api/v1/assessments/{assessment_id}:
    parameters:
      - $ref: '#/components/parameters/AssessmentId'
    get:
      tags: [simulation]
      operationId: getAssessment
      summary: An assessment's status and progress, and once finished its result
      responses:
        '200':
          description: The assessment.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/AssessmentJob'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /api/v1/assessments/{assessment_id}/cancel:
    parameters:
      - $ref: '#/components/parameters/AssessmentId'
    post:
      tags: [simulation]
      operationId: cancelAssessment
      summary: Stop a running assessment (it ends cancelled, without a result)
      responses:
        '202':
          description: The assessment as the stop was asked.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/AssessmentJob'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409':
          description: The assessment has ended already (`not_running`).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/jobs:
    get:
      tags: [jobs]
      operationId: listJobs
      summary: Every job, newest first; with arena_id, that arena's jobs only
      parameters:
        - name: arena_id
          in: query
          required: false
          description: Only this arena's jobs, each with its best design and why it ended.
          schema: {type: integer, minimum: 1}
      responses:
        '422': {$ref: '#/components/responses/Unprocessable'}
        '200':
          description: The jobs, without their events.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/JobList'}
        '401': {$ref: '#/components/responses/Unauthorized'}
    post:
      tags: [jobs]
      operationId: createJob
      summary: Queue a design job, or an experiment job (method experiment)
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/JobRequest'}
            example: {method: demo-cho, arena_id: 1, iterations: 10, budget: 2000, seed: 1}
      responses:
        '202':
          description: The queued job.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/JobView'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '500': {$ref: '#/components/responses/ServerFault'}
        '503':
          description: 100 jobs are already waiting (`queue_full`).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /api/v1/jobs/{job_id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      operationId: getJob
      summary: A job's status, progress, every event so far and its best design
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/JobView'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
  /api/v1/jobs/{job_id}/cancel:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      tags: [jobs]
      operationId: cancelJob
      summary: Stop a job; a running job keeps its best design so far as its result
      responses:
        '202':
          description: The job as the stop was asked (it ends shortly after).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/JobView'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '500': {$ref: '#/components/responses/ServerFault'}
  /api/v1/jobs/{job_id}/restart:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      tags: [jobs]
      operationId: restartJob
      summary: Queue an interrupted, cancelled or failed job again, as a new job
      responses:
        '202':
          description: The new job, with `restarted_from`.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/JobView'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '403': {$ref: '#/components/responses/Forbidden'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '500': {$ref: '#/components/responses/ServerFault'}
        '503':
          description: 100 jobs are already waiting (`queue_full`).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /api/v1/jobs/{job_id}/export.argos:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      operationId: exportJobArgos
      summary: The arena as the job designed on it, as an .argos file, every e-puck running its best PFSM
      responses:
        '200':
          description: The .argos file (ARGoS3 + AutoMoDe run it).
          content:
            application/xml:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '422': {$ref: '#/components/responses/Unprocessable'}
  /api/v1/jobs/{job_id}/portfolio:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      operationId: getJobPortfolio
      summary: A Demonstration-Cho job's most different good designs, told apart by their features
      description: >-
        The lowest-t design first, then each time the design farthest by its expected features from
        those picked, among the better half by t (studio portfolio; docs/reality.md). Each comes with
        its controller, to assess or simulate.
      parameters:
        - {name: size, in: query, schema: {type: integer, minimum: 1, maximum: 20, default: 3}, description: How many designs (K).}
      responses:
        '200':
          description: The designs, fewer than size when the job made fewer.
          content:
            application/json:
              schema:
                type: object
                required: [size, designs]
                additionalProperties: false
                properties:
                  size: {type: integer}
                  designs:
                    type: array
                    items:
                      type: object
                      required: [iteration, t, distance, fsm_config]
                      additionalProperties: false
                      properties:
                        iteration: {type: integer}
                        t: {type: number}
                        distance: {type: number, description: "Its features' distance to the nearest design picked before it (0 for the first)."}
                        fsm_config: {type: string}
                        simplified_fsm_config: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}
        '422': {$ref: '#/components/responses/Unprocessable'}
  /api/v1/jobs/{job_id}/result:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      operationId: getJobResult
      summary: "The job's design result (docs/formats.md section 5), or an experiment job's experiment.json, once there is one"
      responses:
        '200':
          description: The design result file, or the experiment file.
          content:
            application/json:
              schema:
                oneOf:
                  - $ref: '#/components/schemas/DesignResult'
                  - $ref: '#/components/schemas/ExperimentResult'
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotYet'}

components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: The server's --token, when it has one.
    token:
      type: apiKey
      in: query
      name: token
      description: The server's --token as a query parameter (what a browser page is opened with).

  headers:
    ETag:
      description: The arena's revision, quoted; send it back as If-Match with the next change.
      schema: {type: string, pattern: '^"[0-9]+"$'}
      example: '"3"'
    Attachment:
      description: The file name a browser saves the answer under.
      schema: {type: string}

  parameters:
    ArenaId:
      name: arena_id
      in: path
      required: true
      description: The arena's id.
      schema: {type: integer, minimum: 0}
    AssessmentId:
      name: assessment_id
      in: path
      required: true
      description: The assessment's id.
      schema: {type: integer, minimum: 0}
    JobId:
      name: job_id
      in: path
      required: true
      description: The job's id.
      schema: {type: integer, minimum: 0}
    Collection:
      name: collection
      in: path
      required: true
      description: Which of the arena's collections.
      schema: {type: string, enum: [patches, spawns, obstacles, lights, demonstrations]}
    IfMatch:
      name: If-Match
      in: header
      required: false
      description: The revision this change was made against (an ETag of ours). This or `revision` is required.
      schema: {type: string}
      example: '"7"'
    Revision:
      name: revision
      in: query
      required: false
      description: The revision this change was made against, when there is no If-Match.
      schema: {type: integer, minimum: 1}
    ClientId:
      name: X-Client-Id
      in: header
      required: false
      description: Echoed to WebSocket subscribers as `by`, so that a client knows its own changes.
      schema: {type: string}
    Width:
      name: width
      in: query
      required: false
      description: Picture width in pixels.
      schema: {type: integer, minimum: 16, maximum: 4096}
    Height:
      name: height
      in: query
      required: false
      description: Picture height in pixels.
      schema: {type: integer, minimum: 16, maximum: 4096}

  responses:
    ChangedArena:
      description: The arena after the change, at its new revision.
      headers:
        ETag: {$ref: '#/components/headers/ETag'}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ArenaView'}
    ChangedArenaWithElement:
      description: The arena after the change; `element` is the element as stored.
      headers:
        ETag: {$ref: '#/components/headers/ETag'}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/ArenaViewWithElement'}
    Png:
      description: The picture.
      content:
        image/png:
          schema: {type: string, contentEncoding: binary}
    BadRequest:
      description: 'The request cannot be read: a body that is not JSON (`malformed_json`, the message gives the byte), not an object or an empty import (`bad_request`), a revision that is not a positive integer (`bad_revision`). A request that cannot be parsed at all gets `Connection: close`.'
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
          example: {error: {code: malformed_json, message: 'the body is not valid JSON: syntax error at byte 7', path: ''}}
    Unauthorized:
      description: The server has a token and the request does not carry it (`unauthorized`).
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Forbidden:
      description: A write from a browser page of another origin (`foreign_origin`).
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    NotFound:
      description: No such arena, element, revision, job, build, route or preset (`not_found`, `unknown_preset`).
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
          example: {error: {code: not_found, message: there is no job 5, path: ''}}
    StaleRevision:
      description: The arena has moved on (`stale_revision`, with `current_revision`); reload, reapply, retry.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
          example: {error: {code: stale_revision, message: 'arena 1 is at revision 5, not 1: reload it and apply the change again', path: '', current_revision: 5}}
    NotYet:
      description: 'The job cannot do that now: no result yet (`no_result`), no event or design yet (`no_events`, `no_design`), or it is not interrupted, cancelled or failed (`not_restartable`).'
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    PayloadTooLarge:
      description: The body is larger than the server's --max-body (`payload_too_large`).
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Unprocessable:
      description: 'Well-formed JSON that says something impossible, or holds a number no double can hold (`number_out_of_range`): `invalid_arena` (with `problems`), `invalid_element`, `invalid_job`, `invalid_simulation`, `invalid_fsm_config`, `invalid_parameter`, `invalid_picture`, `not_a_pfsm`, `not_demo_cho`; `path` points at it.'
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
          example:
            error:
              code: invalid_arena
              message: "the arena has 1 error, the first at /patches/2/color: unknown colour 'blue' (expected: black, white, gray)"
              path: /patches/2/color
              problems: [{path: /patches/2/color, message: "unknown colour 'blue' (expected: black, white, gray)", severity: error}]
    RevisionRequired:
      description: A change without If-Match or ?revision= (`revision_required`).
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    ServerFault:
      description: The server's own failure, logged on its stderr; nothing was changed (`store_error`, `internal_error`). Bad input never gets it.
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}

  schemas:
    Error:
      type: object
      required: [error]
      additionalProperties: false
      properties:
        error:
          type: object
          required: [code, message, path]
          properties:
            code: {type: string, description: 'What went wrong, for programs: e.g. invalid_arena, stale_revision.'}
            message: {type: string, description: 'What went wrong, for people.'}
            path: {type: string, description: 'The JSON pointer (or query parameter) at fault; empty when none.'}
            problems:
              type: array
              items: {$ref: '#/components/schemas/Problem'}
            current_revision: {type: integer, description: 'With stale_revision: the arena''s revision now.'}
    Problem:
      type: object
      required: [path, message, severity]
      additionalProperties: false
      properties:
        path: {type: string, description: The JSON pointer of the problem (empty in an .argos file).}
        message: {type: string}
        severity: {type: string, enum: [error, warning]}
        line: {type: integer, description: 'In an .argos file: the line of the problem.'}

    Point:
      type: array
      description: x, y in metres.
      prefixItems: [{type: number}, {type: number}]
      minItems: 2
      maxItems: 2
    Pose:
      type: array
      description: x, y in metres and the heading in degrees.
      prefixItems: [{type: number}, {type: number}, {type: number}]
      minItems: 3
      maxItems: 3
    RobotPose:
      type: object
      required: [position]
      additionalProperties: false
      properties:
        position: {$ref: '#/components/schemas/Point'}
        heading_deg: {type: number}
    Mission:
      type: object
      additionalProperties: false
      properties:
        name: {type: string}
        objective: {type: string, description: 'AAC, Homing, SAC, SCA, CFA, SPC, LCN, Foraging, Shift, or empty for a demonstration-only mission.'}
        robots: {type: integer, minimum: 1, maximum: 1000}
        length_s: {type: number}
        ticks_per_second: {type: integer, minimum: 1, maximum: 1000}
        seed: {type: integer, minimum: 0}
        obstacles_after_placement: {type: boolean}
        placement: {type: string, enum: [uniform, reference-grid], description: 'How robots not placed by hand start (docs/formats.md); absent means uniform.'}
        demonstrations_hold: {type: string, enum: [throughout, at-the-end], description: 'When the swarm should be in the demonstrations'' configuration (docs/formats.md); absent means throughout. A Demonstration-Cho job of the incremental protocol without features_over takes its features over the run (throughout) or its second half (at-the-end).'}
        loop_functions:
          type: object
          additionalProperties: false
          properties:
            library: {type: string}
            label: {type: string}
    Shape:
      type: object
      required: [kind]
      additionalProperties: false
      properties:
        kind: {type: string, enum: [regular_polygon, rectangle]}
        sides: {type: integer, minimum: 3}
        side_length: {type: number}
        width: {type: number}
        height: {type: number}
        rotation_deg: {type: number}
        wall_thickness: {type: number}
        wall_height: {type: number}
    Patch:
      type: object
      description: A floor patch (a disk, or a quad of full extents width x height).
      required: [kind, center, color]
      additionalProperties: false
      properties:
        id: {type: integer}
        kind: {type: string, enum: [disk, quad]}
        center: {$ref: '#/components/schemas/Point'}
        diameter: {type: number}
        width: {type: number}
        height: {type: number}
        orientation_deg: {type: number}
        color: {type: string, enum: [black, white, gray]}
    Spawn:
      type: object
      description: A spawn area; robots start uniformly in the union of them.
      required: [kind, center]
      additionalProperties: false
      properties:
        id: {type: integer}
        kind: {type: string, enum: [disk, quad]}
        center: {$ref: '#/components/schemas/Point'}
        diameter: {type: number}
        width: {type: number}
        height: {type: number}
        orientation_deg: {type: number}
    Obstacle:
      type: object
      description: A wall segment.
      required: [center, length]
      additionalProperties: false
      properties:
        id: {type: integer}
        center: {$ref: '#/components/schemas/Point'}
        length: {type: number}
        orientation_deg: {type: number}
        thickness: {type: number}
        height: {type: number}
    Light:
      type: object
      required: [position]
      additionalProperties: false
      properties:
        id: {type: integer}
        position: {$ref: '#/components/schemas/Point'}
        height: {type: number}
        intensity: {type: number}
    Demonstration:
      type: object
      description: "Where the swarm should be (its robots), what it should carry out (its flows, version 2), and when its robots' configuration should hold (its moment, version 2; without one, as the mission's demonstrations_hold says). A demonstration with a flow may place no robot."
      required: [robots]
      additionalProperties: false
      properties:
        id: {type: integer}
        name: {type: string}
        robots:
          type: array
          items: {$ref: '#/components/schemas/RobotPose'}
        flows:
          type: array
          items: {$ref: '#/components/schemas/Flow'}
        moment: {$ref: '#/components/schemas/Moment'}
    Moment:
      description: "When a demonstration's configuration should hold, in seconds from the run's start: one moment, or a window (docs/formats.md, Moments). Validation refuses one outside the run."
      oneOf:
        - {type: object, required: [at_s], additionalProperties: false, properties: {at_s: {type: number, minimum: 0}}}
        - {type: object, required: [from_s, to_s], additionalProperties: false, properties: {from_s: {type: number, minimum: 0}, to_s: {type: number, minimum: 0}}}
    FlowRegion:
      description: "A patch, a spawn area, or every patch of one colour."
      oneOf:
        - {type: object, required: [patch], additionalProperties: false, properties: {patch: {type: integer}}}
        - {type: object, required: [spawn], additionalProperties: false, properties: {spawn: {type: integer}}}
        - {type: object, required: [color], additionalProperties: false, properties: {color: {type: string, enum: [black, white, gray]}}}
    Flow:
      type: object
      description: "Robots should travel from one region to another (docs/formats.md, Flows): a trip is a robot that was in from and then enters to."
      required: [from, to]
      additionalProperties: false
      properties:
        from: {$ref: '#/components/schemas/FlowRegion'}
        to: {$ref: '#/components/schemas/FlowRegion'}
        rate:
          description: "Trips per robot per minute, or as often as they can (the default)."
          oneOf:
            - {type: number, exclusiveMinimum: 0}
            - {type: string, const: as often as they can}
    Element:
      description: An element of the collection the path names (its fields are checked against that collection).
      anyOf:
        - $ref: '#/components/schemas/Patch'
        - $ref: '#/components/schemas/Spawn'
        - $ref: '#/components/schemas/Obstacle'
        - $ref: '#/components/schemas/Light'
        - $ref: '#/components/schemas/Demonstration'
    Arena:
      type: object
      description: An arena document (docs/formats.md section 1). Unknown fields are errors.
      required: [format, version]
      additionalProperties: false
      properties:
        format: {const: swarm-mission-studio/arena}
        version: {type: integer, enum: [1, 2], description: "2 when a demonstration has flows or a moment, or the arena names a reality model; an arena without is written as 1."}
        mission: {$ref: '#/components/schemas/Mission'}
        shape: {$ref: '#/components/schemas/Shape'}
        patches:
          type: array
          items: {$ref: '#/components/schemas/Patch'}
        spawns:
          type: array
          items: {$ref: '#/components/schemas/Spawn'}
        obstacles:
          type: array
          items: {$ref: '#/components/schemas/Obstacle'}
        lights:
          type: array
          items: {$ref: '#/components/schemas/Light'}
        placed_robots:
          type: array
          items: {$ref: '#/components/schemas/RobotPose'}
        demonstrations:
          type: array
          items: {$ref: '#/components/schemas/Demonstration'}
        reality_model: {$ref: '#/components/schemas/RealityModel', description: "How this arena's real robots may differ from the design model: assessments and robust designs draw from it (absent: the studio's model)."}
        next_id: {type: integer, minimum: 0}
    ArenaCreation:
      description: '{} for an empty dodecagon, a preset, a document under `arena`, or a document itself; `name` renames the mission.'
      anyOf:
        - type: object
          additionalProperties: false
          properties:
            preset: {type: string, description: A key of GET /api/v1/presets.}
            name: {type: string}
        - type: object
          required: [arena]
          additionalProperties: false
          properties:
            arena: {$ref: '#/components/schemas/Arena'}
            name: {type: string}
        - $ref: '#/components/schemas/Arena'
    Geometry:
      type: object
      description: The core's own geometry, so that an editor draws what the simulator uses.
      required: [floor, walls, outer_radius]
      additionalProperties: false
      properties:
        floor:
          type: array
          description: The floor inside the walls' inner faces, counter-clockwise.
          items: {$ref: '#/components/schemas/Point'}
        walls:
          type: array
          description: Each wall's footprint (four corners).
          items:
            type: array
            items: {$ref: '#/components/schemas/Point'}
        outer_radius: {type: number}
    ArenaSummary:
      type: object
      required: [id, revision, name, created_at, updated_at, arena, problems, geometry]
      properties:
        id: {type: integer}
        revision: {type: integer, minimum: 1}
        name: {type: string}
        created_at: {type: string, format: date-time}
        updated_at: {type: string, format: date-time}
        arena: {$ref: '#/components/schemas/Arena'}
        problems:
          type: array
          description: What `studio validate` says of the document (warnings; a stored arena has no errors).
          items: {$ref: '#/components/schemas/Problem'}
        geometry: {$ref: '#/components/schemas/Geometry'}
    ArenaView:
      $ref: '#/components/schemas/ArenaSummary'
      unevaluatedProperties: false
    ArenaViewWithElement:
      $ref: '#/components/schemas/ArenaSummary'
      required: [element]
      properties:
        element: {$ref: '#/components/schemas/Element'}
      unevaluatedProperties: false
    ArenaList:
      type: object
      required: [arenas]
      additionalProperties: false
      properties:
        arenas:
          type: array
          items: {$ref: '#/components/schemas/ArenaView'}
    RevisionList:
      type: object
      required: [id, revisions]
      additionalProperties: false
      properties:
        id: {type: integer}
        revisions:
          type: array
          items:
            type: object
            required: [revision, change, created_at]
            additionalProperties: false
            properties:
              revision: {type: integer, minimum: 1}
              change: {type: string, description: 'What made it, e.g. "patched", "element.added patches/9".'}
              created_at: {type: string, format: date-time}
    Deleted:
      type: object
      required: [id, deleted]
      additionalProperties: false
      properties:
        id: {type: integer}
        deleted: {const: true}
    Build:
      type: object
      required: [name, arena_id, revision, created_at, url]
      additionalProperties: false
      properties:
        name: {type: string}
        arena_id: {type: integer}
        revision: {type: integer}
        created_at: {type: string, format: date-time}
        url: {type: string, description: Where GET gives the file.}
        bytes: {type: integer, description: 'The file''s size (in the answer to a build).'}
    BuildList:
      type: object
      required: [builds]
      additionalProperties: false
      properties:
        builds:
          type: array
          items: {$ref: '#/components/schemas/Build'}
    Preset:
      type: object
      required: [key, title]
      additionalProperties: false
      properties:
        key: {type: string}
        title: {type: string}
    PresetList:
      type: object
      required: [presets]
      additionalProperties: false
      properties:
        presets:
          type: array
          items: {$ref: '#/components/schemas/Preset'}

    GrammarParameter:
      type: object
      required: [name, min, max]
      additionalProperties: false
      properties:
        name: {type: string}
        meaning: {type: string}
        min: {type: number}
        max: {type: number}
    GrammarModule:
      type: object
      required: [id, name, parameters]
      additionalProperties: false
      properties:
        id: {type: integer}
        name: {type: string}
        parameters:
          type: array
          items: {$ref: '#/components/schemas/GrammarParameter'}
    Info:
      type: object
      required: [name, version, api, websocket, missions, behaviours, conditions, limits, token_required, routes]
      additionalProperties: false
      properties:
        name: {type: string}
        version: {type: string}
        api: {type: string, description: The API's base path.}
        websocket:
          type: object
          required: [port, path, clients]
          additionalProperties: false
          properties:
            port: {type: integer}
            path: {type: string}
            clients: {type: integer, description: WebSocket clients connected now.}
        missions:
          type: array
          items:
            type: object
            required: [name, title, direction]
            additionalProperties: false
            properties:
              name: {type: string}
              title: {type: string}
              direction: {type: string, enum: [maximise, minimise]}
        behaviours:
          type: array
          items: {$ref: '#/components/schemas/GrammarModule'}
        conditions:
          type: array
          items: {$ref: '#/components/schemas/GrammarModule'}
        limits:
          type: object
          required: [max_body_bytes, simulate_max_runs, simulate_max_length_s, concurrent_jobs, max_queued_jobs]
          additionalProperties: false
          properties:
            max_body_bytes: {type: integer}
            simulate_max_runs: {type: integer}
            simulate_max_length_s: {type: number}
            concurrent_jobs: {type: integer}
            max_queued_jobs: {type: integer}
        token_required: {type: boolean}
        routes:
          type: array
          description: Every route of this server, as the paths of this description.
          items:
            type: object
            required: [method, path]
            additionalProperties: false
            properties:
              method: {type: string, enum: [GET, POST, PUT, PATCH, DELETE]}
              path: {type: string}

    AssessRequest:
      type: object
      description: An arena (stored, or a document), a controller, and optionally the counts, the seed and a reality model.
      additionalProperties: false
      oneOf:
        - required: [arena_id]
        - required: [arena]
      properties:
        arena_id: {type: integer}
        arena: {$ref: '#/components/schemas/Arena'}
        fsm_config: {type: string, description: AutoMoDe's --fsm-config text.}
        weights: {type: string, description: 'EvoStick: 50 weights in [-5, 5], left wheel first.'}
        realities: {type: integer, minimum: 1, maximum: 1000, description: Pseudo-realities to draw (default 10).}
        runs: {type: integer, minimum: 1, maximum: 100, description: Runs in the design model and in each pseudo-reality (default 10).}
        seed: {type: integer, minimum: 0, description: The runs' first seed; the pseudo-realities are drawn from it too (default 1).}
        length_s: {type: number, minimum: 0.1, maximum: 600}
        model: {$ref: '#/components/schemas/RealityModel'}
    RealityModel:
      type: object
      description: A reality model (docs/formats.md section 9); a parameter left out keeps the design model's value.
      required: [format, version, parameters]
      additionalProperties: false
      properties:
        format: {type: string, const: swarm-mission-studio/reality-model}
        version: {type: integer, const: 1}
        parameters:
          type: object
          additionalProperties: false
          properties:
            proximity_noise: {$ref: '#/components/schemas/RealityRange'}
            light_noise: {$ref: '#/components/schemas/RealityRange'}
            ground_noise: {$ref: '#/components/schemas/RealityRange'}
            ground_blur: {$ref: '#/components/schemas/RealityRange'}
            proximity_range: {$ref: '#/components/schemas/RealityRange'}
            light_gain: {$ref: '#/components/schemas/RealityRange'}
            rab_loss: {$ref: '#/components/schemas/RealityRange'}
            rab_range: {$ref: '#/components/schemas/RealityRange'}
            wheel_noise: {$ref: '#/components/schemas/RealityRange'}
            wheel_gain: {$ref: '#/components/schemas/RealityRange'}
    RealityRange:
      type: object
      required: [low, high]
      additionalProperties: false
      properties:
        low: {type: number}
        high: {type: number}
        source: {type: string, description: Where the range comes from.}
    AssessmentJob:
      type: object
      required: [id, status, topic, progress, request]
      additionalProperties: false
      properties:
        id: {type: integer}
        status: {type: string, enum: [running, finished, cancelled, failed]}
        topic: {type: string, description: "The WebSocket topic its progress goes out on."}
        progress:
          type: object
          required: [used, planned]
          properties:
            used: {type: integer, description: Runs done.}
            planned: {type: integer, description: "(realities + 1) x runs."}
        request: {type: object, description: "The request as posted, without a posted arena (and a posted model as \"given\")."}
        error: {type: string}
        result: {$ref: '#/components/schemas/Assessment'}
    Assessment:
      type: object
      required: [mission, objective, controller, realities, runs, first_seed, design_model, pseudo_realities, pseudo_reality_median, drop]
      additionalProperties: false
      properties:
        mission: {type: string}
        objective: {type: string}
        controller: {type: string}
        realities: {type: integer}
        runs: {type: integer}
        first_seed: {type: integer}
        design_model:
          type: object
          required: [median, scores]
          additionalProperties: false
          properties:
            median: {type: number}
            scores: {type: array, items: {type: number}}
        pseudo_realities:
          type: array
          items:
            type: object
            required: [parameters, wheel_gains, scores]
            additionalProperties: false
            properties:
              parameters:
                type: object
                description: The value each parameter took (wheel_gain, the mean over robots and wheels).
                additionalProperties: {type: number}
              wheel_gains:
                type: array
                description: Each robot's left and right wheel gain.
                items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
              scores: {type: array, items: {type: number}}
        pseudo_reality_median: {type: number}
        drop: {type: number, description: The design model's median minus the pseudo-realities' pooled median.}
    SimulateRequest:
      type: object
      description: An arena (stored, or a document) and a controller (a PFSM or EvoStick weights); the rest is optional.
      additionalProperties: false
      oneOf:
        - required: [arena_id]
        - required: [arena]
      properties:
        arena_id: {type: integer}
        arena: {$ref: '#/components/schemas/Arena'}
        fsm_config: {type: string, description: AutoMoDe's --fsm-config text.}
        weights: {type: string, description: 'EvoStick: 50 weights in [-5, 5], left wheel first.'}
        seed: {type: integer, minimum: 0}
        runs: {type: integer, minimum: 1, maximum: 100}
        length_s: {type: number, minimum: 0.1, maximum: 600}
        robots: {type: integer, minimum: 1, maximum: 1000}
        objective: {type: string}
        trace: {type: boolean, description: Also the first run's per-tick poses and states.}
    SimulateResult:
      type: object
      required: [arena, objective, settings, runs]
      additionalProperties: false
      properties:
        arena: {type: string}
        objective: {type: string}
        settings:
          type: object
          required: [robots, ticks, ticks_per_second, physics_substeps]
          additionalProperties: false
          properties:
            robots: {type: integer}
            ticks: {type: integer}
            ticks_per_second: {type: integer}
            physics_substeps: {type: integer}
        runs:
          type: array
          items:
            type: object
            required: [seed, final]
            additionalProperties: false
            properties:
              seed: {type: integer}
              score: {type: number, description: Absent when the arena has no objective.}
              details:
                type: object
                additionalProperties: {type: number}
              final:
                type: array
                items: {$ref: '#/components/schemas/Pose'}
              trips:
                type: array
                description: "An arena with demonstrated flows: the run's trips on each route, in the order the demonstrations first name them (docs/design.md, Flows)."
                items: {type: integer}
        summary:
          type: object
          required: [runs, mean, sd]
          additionalProperties: false
          properties:
            runs: {type: integer}
            mean: {type: number}
            sd: {type: number}
        trace: {$ref: '#/components/schemas/Trace'}
    Trace:
      type: object
      required: [format, version, seed, ticks_per_second, robots, start, ticks]
      additionalProperties: false
      properties:
        format: {const: swarm-mission-studio/trace}
        version: {type: integer}
        seed: {type: integer}
        ticks_per_second: {type: integer}
        robots: {type: integer}
        start:
          type: array
          items: {$ref: '#/components/schemas/Pose'}
        ticks:
          type: array
          items:
            type: object
            required: [poses, states]
            additionalProperties: false
            properties:
              poses:
                type: array
                items: {$ref: '#/components/schemas/Pose'}
              states:
                type: array
                items: {type: integer}

    JobRequest:
      type: object
      required: [method, arena_id]
      additionalProperties: false
      properties:
        method: {type: string, enum: [demo-cho, chocolate, evostick, experiment], description: "experiment: K designs of each of its methods, each scored on the arena's objective (the protocol of thesis chapter 7, as studio experiment)."}
        arena_id: {type: integer}
        budget: {type: integer, minimum: 10, maximum: 10000000, description: 'Simulation runs (Demonstration-Cho: per iteration; an experiment: per design, per iteration for its Demonstration-Cho designs).'}
        designs: {type: integer, minimum: 1, maximum: 100, default: 3, description: "experiment: the designs per method (K)."}
        methods:
          type: array
          description: "experiment: the methods it runs (default all four, run in this order for each k)."
          items: {type: string, enum: [demo-cho, demo-cho-thesis, chocolate, evostick]}
        evaluation_runs: {type: integer, minimum: 1, maximum: 1000, default: 1, description: "experiment: the runs scoring each final design on the objective (the thesis: one)."}
        seed: {type: integer, minimum: 0}
        iterations: {type: integer, minimum: 1, maximum: 10000, default: 10, description: Demonstration-Cho's N.}
        features: {type: string, enum: [final, patches, hungarian], default: final}
        features_over: {type: string, enum: [end, run, late], description: "Demonstration-Cho: a run's features are its final state's (end), their mean over 10 moments of the run (run) or over the last 5 of them (late, the run's second half). Default: end for the thesis protocol; for the incremental one run, or late when the arena's mission.demonstrations_hold is at-the-end."}
        test_type: {type: string, enum: [F-test, t-test, t-test-bonferroni, t-test-holm], default: F-test}
        length_s: {type: number, description: "The run length (absent or 0, the arena's)."}
        evaluate: {type: integer, minimum: 0, maximum: 100000, default: 0, description: Held-out runs scoring the final controller.}
        evaluate_seed: {type: integer, minimum: 0, default: 100000}
        protocol: {type: string, enum: [incremental, thesis], default: incremental}
        patience: {type: integer, minimum: 0, maximum: 10000, default: 3, description: "The incremental protocol ends after this many iterations in a row with no lower t (0: never)."}
        restarts: {type: integer, minimum: 0, maximum: 10000, default: 1, description: "How many times a new line (a race from uniform samples alone) starts where patience would end the design."}
        epsilon: {type: number, minimum: 0, description: "The incremental protocol ends at t <= epsilon, and a design closer to the demonstrations than the lowest-t one by more than epsilon is its best. Absent: the demonstrations' standard error."}
        robust: {type: boolean, default: false, description: "Robust design (docs/reality.md): each of the design's runs in the pseudo-reality its seed draws from the arena's reality model, else the studio's, so an irace instance or an EvoStick seed is a seed and a pseudo-reality. evaluate still scores in the design model. Not for an experiment."}
    JobSettings:
      type: object
      description: The settings the job runs with (those of its method).
      required: [budget, seed, length_s]
      additionalProperties: false
      properties:
        budget: {type: integer}
        seed: {type: integer}
        length_s: {type: number}
        iterations: {type: integer}
        features: {type: string}
        features_over: {type: string}
        protocol: {type: string}
        patience: {type: integer}
        restarts: {type: integer}
        best_by: {type: string, const: t-or-closer, description: "An incremental Demonstration-Cho job's rule for its best design (docs/design.md, \"The best design\"); jobs stored without it took the lowest-t design and do not restart (the studio at commit dc86a0b restarts them)."}
        warm_start: {type: string, deprecated: true, description: "Recorded by jobs of a studio up to commit 78dcf73; a job made with any but continue shows and renders, and does not restart."}
        progress: {type: string, deprecated: true, description: "As warm_start: any but lower was retired."}
        stall_growth: {type: number, deprecated: true, description: "As warm_start: any but 1 was retired."}
        epsilon: {type: number}
        test_type: {type: string}
        evaluate: {type: integer}
        evaluate_seed: {type: integer}
        robust: {type: boolean, const: true, description: "Present on a robust design's job."}
        designs: {type: integer}
        methods:
          type: array
          items: {type: string}
        evaluation_runs: {type: integer}
    JobSummary:
      type: object
      required: [id, method, arena_id, arena_revision, settings, status, error, created_at, started_at, finished_at, progress, event_count, restarted_from]
      properties:
        id: {type: integer}
        method: {type: string, enum: [demo-cho, chocolate, evostick, experiment]}
        arena_id: {type: integer}
        arena_revision: {type: integer, description: The revision of the arena the job runs on (its own copy).}
        settings: {$ref: '#/components/schemas/JobSettings'}
        status: {type: string, enum: [queued, running, finished, cancelled, failed, interrupted]}
        error: {type: string, description: 'Why it failed (empty otherwise).'}
        created_at: {type: string, format: date-time}
        started_at: {type: string, description: 'Empty until it starts.'}
        finished_at: {type: string, description: 'Empty until it ends.'}
        progress:
          type: object
          required: [used, planned]
          additionalProperties: false
          properties:
            used: {type: integer}
            planned: {type: integer}
        event_count: {type: integer}
        restarted_from: {type: [integer, 'null']}
        queue_position:
          type: integer
          minimum: 1
          description: A queued job's place in the queue (1 runs next); absent otherwise.
        waits_for:
          type: array
          description: A queued job's jobs ahead of it, running first, then those queued before it.
          items:
            type: object
            required: [id, status]
            additionalProperties: false
            properties:
              id: {type: integer}
              status: {type: string, enum: [running, queued]}
        best:
          description: In an arena's list and a job's view, the best design so far (null before there is one).
        has_result: {type: boolean, description: "In an arena's list and a job's view: whether the job has a result."}
        ending: {$ref: '#/components/schemas/JobEnding'}
    JobEnding:
      description: Why a job with a result ended (null without one).
      oneOf:
        - type: 'null'
        - type: object
          required: [end]
          additionalProperties: false
          properties:
            end: {type: string, enum: [iterations, matched, converged, no-progress, budget, designs, stopped], description: "Demonstration-Cho's end rule (docs/design.md); an Objective-Cho or -Evo design ends with its budget, an experiment with its designs, or stopped."}
            iterations: {type: integer, description: The iterations a Demonstration-Cho design made after its first design.}
            designs: {type: integer, description: "The designs an experiment finished."}
            runs_used: {type: integer, description: "The simulations it made (an experiment: its designs', their final scoring not counted)."}
    JobListItem:
      $ref: '#/components/schemas/JobSummary'
      unevaluatedProperties: false
    JobList:
      type: object
      required: [jobs]
      additionalProperties: false
      properties:
        jobs:
          type: array
          items: {$ref: '#/components/schemas/JobListItem'}
    JobView:
      $ref: '#/components/schemas/JobSummary'
      required: [best, events, has_result]
      properties:
        best:
          description: The best design so far (null before there is one).
          oneOf:
            - type: 'null'
            - type: object
              additionalProperties: false
              properties:
                fsm_config: {type: string}
                weights: {type: string}
                t: {type: number}
                true_score: {type: [number, 'null']}
                mean_score: {type: number}
                runs: {type: integer}
        events:
          type: array
          items:
            type: object
            required: [seq, event]
            additionalProperties: false
            properties:
              seq: {type: integer, minimum: 1}
              event:
                oneOf:
                  - $ref: '#/components/schemas/DemoChoEvent'
                  - $ref: '#/components/schemas/IraceEvent'
                  - $ref: '#/components/schemas/ExperimentDesign'
        has_result: {type: boolean}
      unevaluatedProperties: false
    DemoChoEvent:
      type: object
      description: One iteration of a Demonstration-Cho design's t-curve.
      required: [iteration, t, w_norm, design, best_design, best_t, runs_used]
      additionalProperties: false
      properties:
        iteration: {type: integer}
        t: {type: number}
        w_norm: {type: number}
        design: {type: string}
        best_design: {type: string}
        best_t: {type: number}
        best_true_score: {type: [number, 'null']}
        runs_used: {type: integer}
        simulations: {type: integer}
        cache_hits: {type: integer}
        evaluations: {type: integer}
        features:
          type: array
          items: {type: number}
        cache_runs: {type: integer}
    ExperimentDesign:
      type: object
      description: "One finished design of an experiment, as experiment.json's designs hold it (an experiment job's event)."
      required: [method, design, seed, score, controller, runs]
      additionalProperties: false
      properties:
        method: {type: string, enum: [demo-cho, demo-cho-thesis, chocolate, evostick]}
        design: {type: integer, minimum: 1, description: "k, from 1 to K."}
        seed: {type: integer}
        score: {type: number, description: "The mean score on the objective over the experiment's evaluation_runs."}
        controller: {type: string, description: "An --fsm-config, or EvoStick's weights."}
        runs: {type: integer, description: The simulations the design used.}
        t_curve:
          type: array
          items: {type: number}
        simulations:
          type: array
          items: {type: integer}
        iteration_designs:
          type: array
          items: {type: string}
    ExperimentResult:
      type: object
      description: "An experiment file (docs/design.md, \"The experiment\"): what studio experiment writes as experiment.json."
      required: [format, version, arena, objective, designs_per_method, methods, iterations, budget, evaluation_runs, seed, stopped, designs]
      properties:
        format: {const: swarm-mission-studio/experiment}
        version: {type: integer}
        arena: {type: string}
        objective: {type: string}
        designs_per_method: {type: integer}
        methods:
          type: array
          items: {type: string}
        iterations: {type: integer}
        budget: {type: integer}
        evaluation_runs: {type: integer}
        seed: {type: integer}
        stopped: {type: boolean}
        designs:
          type: array
          items: {$ref: '#/components/schemas/ExperimentDesign'}
    IraceEvent:
      type: object
      description: One irace iteration or EvoStick generation.
      required: [iteration, budget_used, elites]
      additionalProperties: false
      properties:
        iteration: {type: integer}
        budget_used: {type: integer}
        elites:
          type: array
          items:
            type: object
            required: [mean_score, runs]
            additionalProperties: false
            properties:
              fsm_config: {type: string}
              weights: {type: string}
              mean_score: {type: number}
              runs: {type: integer}
    DesignResult:
      type: object
      description: A design result file (docs/formats.md section 5, docs/design.md "Result file").
      required: [format, version, method, arena, objective, seed, stopped, seconds]
      properties:
        format: {const: swarm-mission-studio/design}
        version: {type: integer, description: "2 since the result carries its arena; 1 before."}
        method: {type: string, enum: [demo-cho, chocolate, evostick]}
        arena: {type: string, description: The mission's name.}
        arena_as_designed: {$ref: '#/components/schemas/Arena', description: "The arena as the design ran on it, its length_s override included (version 2)."}
        objective: {type: string}
        seed: {type: integer}
        stopped: {type: boolean}
        seconds: {type: number}
        robust:
          type: object
          description: "A robust design's (design --robust, a job's robust): the reality model its runs drew their pseudo-realities from."
          required: [reality_digest, reality_model]
          additionalProperties: false
          properties:
            reality_digest: {type: string, description: "text_digest of the model's JSON as the studio writes it; its run cache names the same."}
            reality_model: {$ref: '#/components/schemas/RealityModel'}
        held_out:
          type: object
          required: [runs, first_seed, mean, sd]
          properties:
            runs: {type: integer}
            first_seed: {type: integer}
            mean: {type: number}
            sd: {type: number}
