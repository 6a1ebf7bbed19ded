<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>ParameterCatalog</name>
    <message>
        <source>Coarse cell size for the geometry-presence filter</source>
        <translation>Tamaño de celda gruesa del filtro de presencia de geometría</translation>
    </message>
    <message>
        <source>Probe lattice spacing</source>
        <translation>Separación de la rejilla de sondas</translation>
    </message>
    <message>
        <source>Rays cast per probe for the inner shell</source>
        <translation>Rayos lanzados por sonda para la envolvente interior</translation>
    </message>
    <message>
        <source>Base voxel size (ICP level)</source>
        <translation>Tamaño de vóxel base (nivel ICP)</translation>
    </message>
    <message>
        <source>Fine voxel size (precision RANSAC level)</source>
        <translation>Tamaño de vóxel fino (nivel RANSAC de precisión)</translation>
    </message>
    <message>
        <source>Coarse voxel size (room search level)</source>
        <translation>Tamaño de vóxel grueso (nivel de búsqueda de sala)</translation>
    </message>
    <message>
        <source>Normal radius as a multiple of the level&apos;s voxel</source>
        <translation>Radio de normales como múltiplo del vóxel del nivel</translation>
    </message>
    <message>
        <source>Nearest points used for a normal</source>
        <translation>Puntos más cercanos usados para una normal</translation>
    </message>
    <message>
        <source>FPFH radius as a multiple of the level&apos;s voxel</source>
        <translation>Radio FPFH como múltiplo del vóxel del nivel</translation>
    </message>
    <message>
        <source>Probes closer than this to a surface are dropped</source>
        <translation>Se descartan las sondas más cercanas a una superficie</translation>
    </message>
    <message>
        <source>Probes higher above the floor join the room below them</source>
        <translation>Las sondas más altas sobre el suelo se unen a la sala de debajo</translation>
    </message>
    <message>
        <source>Longest probe-to-probe sight line tested</source>
        <translation>Línea de visión más larga probada entre sondas</translation>
    </message>
    <message>
        <source>Sight lines sampled per probe</source>
        <translation>Líneas de visión muestreadas por sonda</translation>
    </message>
    <message>
        <source>Share of sight lines seen between two clusters to merge them</source>
        <translation>Proporción de líneas de visión entre dos grupos para unirlos</translation>
    </message>
    <message>
        <source>Modularity resolution of the room clustering (higher: smaller rooms)</source>
        <translation>Resolución de modularidad del agrupamiento de salas (mayor: salas más pequeñas)</translation>
    </message>
    <message>
        <source>Smaller clusters join a neighbour or are dropped</source>
        <translation>Los grupos más pequeños se unen a un vecino o se descartan</translation>
    </message>
    <message>
        <source>Longest shell ray kept (0 = no limit)</source>
        <translation>Rayo de envolvente más largo que se conserva (0 = sin límite)</translation>
    </message>
    <message>
        <source>Random seed for ray directions and sight lines</source>
        <translation>Semilla aleatoria de direcciones de rayos y líneas de visión</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Add a headset</source>
        <translation>Añadir unas gafas</translation>
    </message>
    <message>
        <source>The Device Portal address: https://IP on Wi-Fi, http://127.0.0.1:10080 over USB</source>
        <translation>La dirección del Device Portal: https://IP por Wi-Fi, http://127.0.0.1:10080 por USB</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Dirección</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Usuario</translation>
    </message>
    <message>
        <source>Device Portal password</source>
        <translation>Contraseña del Device Portal</translation>
    </message>
    <message>
        <source>Password for %1 (kept only while Plumb Studio runs):</source>
        <translation>Contraseña de %1 (se guarda solo mientras Plumb Studio está abierto):</translation>
    </message>
    <message>
        <source>Trust this headset?</source>
        <translation>¿Confiar en estas gafas?</translation>
    </message>
    <message>
        <source>&lt;p&gt;%1 presents a certificate Plumb has not seen before.&lt;/p&gt;&lt;p&gt;SHA-256:&lt;br&gt;&lt;tt&gt;%2&lt;/tt&gt;&lt;/p&gt;&lt;p&gt;Compare it with the fingerprint the headset shows (Device Portal, Security). Trust it and remember it?&lt;/p&gt;</source>
        <translation>&lt;p&gt;%1 presenta un certificado que Plumb no ha visto antes.&lt;/p&gt;&lt;p&gt;SHA-256:&lt;br&gt;&lt;tt&gt;%2&lt;/tt&gt;&lt;/p&gt;&lt;p&gt;Compárelo con la huella que muestran las gafas (Device Portal, Seguridad). ¿Confiar en él y recordarlo?&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Update the topics</source>
        <translation>Actualizar los temas</translation>
    </message>
    <message>
        <source>Plumb adds this review to the topics of %1: the figures of findings still there, &apos;verified&apos; on elements now within tolerance, new topics for new findings. The result is a new file; %1 stays as it is.</source>
        <translation>Plumb añade esta revisión a los temas de %1: las cifras de los hallazgos que siguen, «verified» en los elementos que ahora están dentro de la tolerancia, temas nuevos para los hallazgos nuevos. El resultado es un archivo nuevo; %1 queda como está.</translation>
    </message>
    <message>
        <source>As the archive</source>
        <translation>Como el archivo</translation>
    </message>
    <message>
        <source>BCF 2.1</source>
        <translation>BCF 2.1</translation>
    </message>
    <message>
        <source>BCF 3.0</source>
        <translation>BCF 3.0</translation>
    </message>
    <message>
        <source>Close the topics verified within tolerance</source>
        <translation>Cerrar los temas verificados dentro de la tolerancia</translation>
    </message>
    <message>
        <source>With the closed status the archive&apos;s extensions name. Left unticked, the coordinator decides in the tracker.</source>
        <translation>Con el estado de cierre que nombran las extensiones del archivo. Sin marcar, la coordinación decide en el gestor de incidencias.</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
</context>
<context>
    <name>plumb::ErrorText</name>
    <message>
        <source>Cannot open &apos;%1&apos;: %2.</source>
        <translation>No se puede abrir &apos;%1&apos;: %2.</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2.</source>
        <translation>No se puede leer &apos;%1&apos;: %2.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is incomplete: %2. Copy or download it again.</source>
        <translation>&apos;%1&apos; está incompleto: %2. Cópielo o descárguelo de nuevo.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is damaged: %2. Copy or download it again.</source>
        <translation>&apos;%1&apos; está dañado: %2. Cópielo o descárguelo de nuevo.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; was written by a newer Plumb: %2.</source>
        <translation>&apos;%1&apos; lo escribió una versión más reciente de Plumb: %2.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a format Plumb reads: %2.</source>
        <translation>&apos;%1&apos; no está en un formato que Plumb lea: %2.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; does not look like a building: %2. A pack needs rooms enclosed by walls, floors and ceilings.</source>
        <translation>&apos;%1&apos; no parece un edificio: %2. Un paquete necesita habitaciones cerradas por muros, suelos y techos.</translation>
    </message>
    <message>
        <source>Invalid setting: %2.</source>
        <translation>Ajuste no válido: %2.</translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2.</source>
        <translation>No se puede escribir &apos;%1&apos;: %2.</translation>
    </message>
    <message>
        <source>Cannot process &apos;%1&apos;: %2.</source>
        <translation>No se puede procesar &apos;%1&apos;: %2.</translation>
    </message>
    <message>
        <source>Cancelled; nothing was written.</source>
        <translation>Cancelado; no se ha escrito nada.</translation>
    </message>
    <message>
        <source>the input</source>
        <translation>la entrada</translation>
    </message>
</context>
<context>
    <name>plumb::studio::DeviationHistogram</name>
    <message>
        <source>Signed deviation of the captured points on elements, -50 to +50 mm; points with no element (clutter) are not counted</source>
        <translation>Desviación con signo de los puntos capturados sobre elementos, de -50 a +50 mm; los puntos sin elemento (objetos ajenos) no se cuentan</translation>
    </message>
    <message>
        <source>%1 points on elements, %2 beyond the scale, %3 with no element</source>
        <translation>%1 puntos sobre elementos, %2 fuera de la escala, %3 sin elemento</translation>
    </message>
</context>
<context>
    <name>plumb::studio::DeviceWork</name>
    <message>
        <source>Pull the session into</source>
        <translation>Traer la sesión a</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivos</translation>
    </message>
    <message>
        <source>Connecting to %1</source>
        <translation>Conectando con %1</translation>
    </message>
    <message>
        <source>%1 added: the Plumb app is %2.</source>
        <translation>%1 añadidas: la aplicación Plumb es %2.</translation>
    </message>
    <message>
        <source>Listing the sessions on %1</source>
        <translation>Listando las sesiones de %1</translation>
    </message>
    <message>
        <source>Connected to %1: %2 sessions.</source>
        <translation>Conectado con %1: %2 sesiones.</translation>
    </message>
    <message>
        <source>Pushing %1 to %2</source>
        <translation>Enviando %1 a %2</translation>
    </message>
    <message>
        <source>%1 is active on %2 (SHA-256 %3).</source>
        <translation>%1 está activo en %2 (SHA-256 %3).</translation>
    </message>
    <message>
        <source>Pulling %1</source>
        <translation>Trayendo %1</translation>
    </message>
    <message>
        <source>%1 pulled into %2: %3 files, verified.</source>
        <translation>%1 traída a %2: %3 archivos, verificados.</translation>
    </message>
    <message>
        <source>Delete a session</source>
        <translation>Eliminar una sesión</translation>
    </message>
    <message>
        <source>Delete %1 from %2? This cannot be undone.</source>
        <translation>¿Eliminar %1 de %2? No se puede deshacer.</translation>
    </message>
    <message>
        <source>Deleting %1</source>
        <translation>Eliminando %1</translation>
    </message>
</context>
<context>
    <name>plumb::studio::DevicesPanel</name>
    <message>
        <source>No headset yet: add one.</source>
        <translation>Aún no hay gafas: añada unas.</translation>
    </message>
    <message>
        <source>Add...</source>
        <translation>Añadir...</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Push pack</source>
        <translation>Enviar paquete</translation>
    </message>
    <message>
        <source>Pull...</source>
        <translation>Traer...</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sesión</translation>
    </message>
    <message>
        <source>Size (MB)</source>
        <translation>Tamaño (MB)</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Add a headset by its Device Portal address</source>
        <translation>Añadir unas gafas por su dirección del Device Portal</translation>
    </message>
    <message>
        <source>Connect and list the sessions recorded on the headset</source>
        <translation>Conectar y listar las sesiones grabadas en las gafas</translation>
    </message>
    <message>
        <source>Send the current pack and wait until the headset activates it</source>
        <translation>Enviar el paquete actual y esperar a que las gafas lo activen</translation>
    </message>
    <message>
        <source>Copy the selected session here, verified file by file</source>
        <translation>Copiar aquí la sesión seleccionada, verificada archivo por archivo</translation>
    </message>
    <message>
        <source>Delete the selected session from the headset</source>
        <translation>Eliminar la sesión seleccionada de las gafas</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>terminada</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>grabando</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Sala</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation>Registro</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>Ajuste</translation>
    </message>
    <message>
        <source>Started %1</source>
        <translation>Iniciada %1</translation>
    </message>
</context>
<context>
    <name>plumb::studio::MainWindow</name>
    <message>
        <source>Open a model to start (File &gt; Open Model).</source>
        <translation>Abra un modelo para empezar (Archivo &gt; Abrir modelo).</translation>
    </message>
    <message>
        <source>Plumb Studio</source>
        <translation>Plumb Studio</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modelo</translation>
    </message>
    <message>
        <source>Pack</source>
        <translation>Paquete</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revisión</translation>
    </message>
    <message>
        <source>Save pack as</source>
        <translation>Guardar paquete como</translation>
    </message>
    <message>
        <source>Plumb packs (*.plumbpack)</source>
        <translation>Paquetes Plumb (*.plumbpack)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>Open &amp;Model...</source>
        <translation>Abrir &amp;modelo...</translation>
    </message>
    <message>
        <source>Open a building model</source>
        <translation>Abrir un modelo de edificio</translation>
    </message>
    <message>
        <source>Building models (*.ifc *.glb *.gltf *.fbx *.obj *.dae *.world);;All files (*)</source>
        <translation>Modelos de edificio (*.ifc *.glb *.gltf *.fbx *.obj *.dae *.world);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Open &amp;Pack...</source>
        <translation>Abrir &amp;paquete...</translation>
    </message>
    <message>
        <source>Open a pack</source>
        <translation>Abrir un paquete</translation>
    </message>
    <message>
        <source>Open &amp;Session...</source>
        <translation>Abrir &amp;sesión...</translation>
    </message>
    <message>
        <source>Open a recorded session</source>
        <translation>Abrir una sesión grabada</translation>
    </message>
    <message>
        <source>&amp;Export Report...</source>
        <translation>&amp;Exportar informe...</translation>
    </message>
    <message>
        <source>Export the review</source>
        <translation>Exportar la revisión</translation>
    </message>
    <message>
        <source>PDF report (*.pdf);;Element table (*.csv);;BCF 2.1 (*.bcf);;BCF 3.0 (*.bcfzip);;Deviation points (*.ply)</source>
        <translation>Informe PDF (*.pdf);;Tabla de elementos (*.csv);;BCF 2.1 (*.bcf);;BCF 3.0 (*.bcfzip);;Puntos de desviación (*.ply)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Edición</translation>
    </message>
    <message>
        <source>&amp;Find Element</source>
        <translation>&amp;Buscar elemento</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Reset Camera</source>
        <translation>&amp;Restablecer cámara</translation>
    </message>
    <message>
        <source>&amp;Hide Points</source>
        <translation>&amp;Ocultar puntos</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Herramientas</translation>
    </message>
    <message>
        <source>&amp;Build Pack...</source>
        <translation>&amp;Crear paquete...</translation>
    </message>
    <message>
        <source>&amp;Cancel Task</source>
        <translation>&amp;Cancelar tarea</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About Plumb Studio</source>
        <translation>&amp;Acerca de Plumb Studio</translation>
    </message>
    <message>
        <source>About Plumb Studio</source>
        <translation>Acerca de Plumb Studio</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Abriendo %1</translation>
    </message>
    <message>
        <source>%1: %2 elements, %3 triangles.</source>
        <translation>%1: %2 elementos, %3 triángulos.</translation>
    </message>
    <message>
        <source>Reading the pack %1</source>
        <translation>Leyendo el paquete %1</translation>
    </message>
    <message>
        <source>%1: %2 workspaces, verified (SHA-256 %3).</source>
        <translation>%1: %2 espacios de trabajo, verificado (SHA-256 %3).</translation>
    </message>
    <message>
        <source>Invalid parameter</source>
        <translation>Parámetro no válido</translation>
    </message>
    <message>
        <source>Building the pack</source>
        <translation>Creando el paquete</translation>
    </message>
    <message>
        <source>%1 workspaces; points base %2, fine %3, coarse %4; %5 MB, built in %6 s.</source>
        <translation>%1 espacios de trabajo; puntos base %2, fino %3, grueso %4; %5 MB, creado en %6 s.</translation>
    </message>
    <message>
        <source>Pack written to %1.</source>
        <translation>Paquete escrito en %1.</translation>
    </message>
    <message>
        <source>Demo</source>
        <translation>Demostración</translation>
    </message>
    <message>
        <source>The sample site is not in %1 yet. Run &apos;plumb demo -o %1&apos; first (it generates the site, its pack and a recorded session).</source>
        <translation>La obra de ejemplo aún no está en %1. Ejecute primero &apos;plumb demo -o %1&apos; (genera la obra, su paquete y una sesión grabada).</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Dispositivos</translation>
    </message>
    <message>
        <source>Open P&amp;roject...</source>
        <translation>Abrir p&amp;royecto...</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>Abrir un proyecto</translation>
    </message>
    <message>
        <source>Plumb projects (*.plumbsite)</source>
        <translation>Proyectos Plumb (*.plumbsite)</translation>
    </message>
    <message>
        <source>Recent Projects</source>
        <translation>Proyectos recientes</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>&amp;Guardar proyecto</translation>
    </message>
    <message>
        <source>Save the project as</source>
        <translation>Guardar el proyecto como</translation>
    </message>
    <message>
        <source>Save Project &amp;As...</source>
        <translation>Guardar proyecto &amp;como...</translation>
    </message>
    <message>
        <source>The model has changed</source>
        <translation>El modelo ha cambiado</translation>
    </message>
    <message>
        <source>%1 is not the file the project was saved with (its SHA-256 differs). Build the pack again before pushing it.</source>
        <translation>%1 no es el archivo con el que se guardó el proyecto (su SHA-256 es distinto). Vuelva a crear el paquete antes de enviarlo.</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Guardar el proyecto</translation>
    </message>
    <message>
        <source>Project saved to %1.</source>
        <translation>Proyecto guardado en %1.</translation>
    </message>
    <message>
        <source>Distance: %1 m</source>
        <translation>Distancia: %1 m</translation>
    </message>
    <message>
        <source>&amp;Section</source>
        <translation>&amp;Sección</translation>
    </message>
    <message>
        <source>Cut the model away above the section height</source>
        <translation>Cortar el modelo por encima de la altura de sección</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <source>Section height (model frame)</source>
        <translation>Altura de sección (sistema del modelo)</translation>
    </message>
    <message>
        <source>&amp;Measure</source>
        <translation>&amp;Medir</translation>
    </message>
    <message>
        <source>Measure: click two points on the model.</source>
        <translation>Medir: haga clic en dos puntos del modelo.</translation>
    </message>
    <message>
        <source>Measure the distance between two points on the model (M)</source>
        <translation>Medir la distancia entre dos puntos del modelo (M)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>Section &amp;Box Around Selection</source>
        <translation>Caja de sección alrededor de la &amp;selección</translation>
    </message>
    <message>
        <source>Select an element or a workspace first.</source>
        <translation>Seleccione antes un elemento o un espacio de trabajo.</translation>
    </message>
    <message>
        <source>Keep only what lies within a box around the selected element, or else the selected workspace, with a margin (B)</source>
        <translation>Mostrar solo lo que está dentro de una caja alrededor del elemento seleccionado, o si no del espacio de trabajo seleccionado, con un margen (B)</translation>
    </message>
    <message>
        <source>Plumb Studio speaks the new language from its next start.</source>
        <translation>Plumb Studio usará el nuevo idioma a partir del próximo inicio.</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Plumb Studio %1&lt;/h3&gt;&lt;p&gt;Prepares construction sites for mixed reality and reviews what a HoloLens 2 recorded against the building model.&lt;/p&gt;&lt;p&gt;Built with %2.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Plumb Studio %1&lt;/h3&gt;&lt;p&gt;Prepara obras para la realidad mixta y revisa lo que grabó un HoloLens 2 frente al modelo del edificio.&lt;/p&gt;&lt;p&gt;Compilado con %2.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Printed side of the next marker placed (0.10 to 0.25 m recommended; at least 0.05 m)</source>
        <translation>Lado impreso del próximo marcador (se recomiendan de 0,10 a 0,25 m; como mínimo 0,05 m)</translation>
    </message>
    <message>
        <source>Place &amp;Marker</source>
        <translation>Colocar &amp;marcador</translation>
    </message>
    <message>
        <source>Place a marker: click the wall (or floor) it goes on.</source>
        <translation>Colocar un marcador: haga clic en la pared (o el suelo) donde va.</translation>
    </message>
    <message>
        <source>Place a QR marker where you click on the model; it takes the surface&apos;s orientation and goes into the pack (Q)</source>
        <translation>Colocar un marcador QR donde haga clic en el modelo; toma la orientación de la superficie y entra en el paquete (Q)</translation>
    </message>
    <message>
        <source>Export Marker &amp;Sheet...</source>
        <translation>Exportar &amp;hoja de marcadores...</translation>
    </message>
    <message>
        <source>Save the marker sheet as</source>
        <translation>Guardar la hoja de marcadores como</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>The pack&apos;s QR codes at their true printed size, one per page, with where each one goes</source>
        <translation>Los códigos QR del paquete a su tamaño real de impresión, uno por página, con dónde va cada uno</translation>
    </message>
    <message>
        <source>Topics</source>
        <translation>Temas</translation>
    </message>
    <message>
        <source>Open &amp;Topics (BCF)...</source>
        <translation>Abrir &amp;temas (BCF)...</translation>
    </message>
    <message>
        <source>Open the site&apos;s topics</source>
        <translation>Abrir los temas de la obra</translation>
    </message>
    <message>
        <source>BCF archives (*.bcf *.bcfzip)</source>
        <translation>Archivos BCF (*.bcf *.bcfzip)</translation>
    </message>
    <message>
        <source>&amp;Update Topics from Review...</source>
        <translation>&amp;Actualizar los temas con la revisión...</translation>
    </message>
    <message>
        <source>The coordinator&apos;s topics</source>
        <translation>Los temas de la coordinación</translation>
    </message>
    <message>
        <source>Write the updated topics to</source>
        <translation>Escribir los temas actualizados en</translation>
    </message>
</context>
<context>
    <name>plumb::studio::ModelTreePanel</name>
    <message>
        <source>Search elements (name, type, GlobalId)</source>
        <translation>Buscar elementos (nombre, tipo, GlobalId)</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Elemento</translation>
    </message>
    <message>
        <source>GlobalId</source>
        <translation>GlobalId</translation>
    </message>
    <message>
        <source>(no storey)</source>
        <translation>(sin planta)</translation>
    </message>
    <message>
        <source>(no type)</source>
        <translation>(sin tipo)</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(sin nombre)</translation>
    </message>
</context>
<context>
    <name>plumb::studio::PackPanel</name>
    <message>
        <source>Build pack...</source>
        <translation>Crear paquete...</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Prepare the pack with these parameters (Ctrl+B)</source>
        <translation>Preparar el paquete con estos parámetros (Ctrl+B)</translation>
    </message>
    <message>
        <source>Base level</source>
        <translation>Nivel base</translation>
    </message>
    <message>
        <source>Fine level</source>
        <translation>Nivel fino</translation>
    </message>
    <message>
        <source>Coarse level</source>
        <translation>Nivel grueso</translation>
    </message>
    <message>
        <source>Base level by element</source>
        <translation>Nivel base por elemento</translation>
    </message>
    <message>
        <source>Which inner-shell points to preview, and how to colour them</source>
        <translation>Qué puntos de la envolvente interior mostrar y cómo colorearlos</translation>
    </message>
    <message>
        <source>Click a workspace to preview its inner shell</source>
        <translation>Haga clic en un espacio de trabajo para ver su envolvente interior</translation>
    </message>
    <message>
        <source>Write pack with edits</source>
        <translation>Escribir paquete con cambios</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Unir</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Dividir</translation>
    </message>
    <message>
        <source>Preview workspaces</source>
        <translation>Vista previa de espacios</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>En vivo</translation>
    </message>
    <message>
        <source>Show the grid cells kept, the probes, the sight lines between them and the workspaces they form, without casting the shells</source>
        <translation>Mostrar las celdas de la cuadrícula conservadas, las sondas, las líneas de visión entre ellas y los espacios de trabajo que forman, sin lanzar las envolventes</translation>
    </message>
    <message>
        <source>Preview again whenever a parameter changes (only the stages it affects are recomputed)</source>
        <translation>Repetir la vista previa cada vez que cambia un parámetro (solo se recalculan las etapas afectadas)</translation>
    </message>
    <message>
        <source>Merge the two selected workspaces into one (a room the grouping cut in two); only the merged workspace is rebuilt</source>
        <translation>Unir los dos espacios de trabajo seleccionados en uno (una sala que la agrupación partió en dos); solo se reconstruye el espacio unido</translation>
    </message>
    <message>
        <source>Split the selected workspace in two (two rooms the grouping joined), by its own sight lines; only its halves are rebuilt</source>
        <translation>Dividir el espacio de trabajo seleccionado en dos (dos salas que la agrupación unió), según sus propias líneas de visión; solo se reconstruyen sus mitades</translation>
    </message>
    <message>
        <source>Open the model the pack was prepared from to merge or split</source>
        <translation>Abra el modelo con el que se preparó el paquete para unir o dividir</translation>
    </message>
    <message>
        <source>Rewrite the pack with the edited workspaces: renamed, left out, merged or split</source>
        <translation>Reescribir el paquete con los espacios de trabajo editados: renombrados, excluidos, unidos o divididos</translation>
    </message>
</context>
<context>
    <name>plumb::studio::ReviewPanel</name>
    <message>
        <source>Open a session to review it (File &gt; Open Session).</source>
        <translation>Abra una sesión para revisarla (Archivo &gt; Abrir sesión).</translation>
    </message>
    <message>
        <source>DIN 18202 (structure)</source>
        <translation>DIN 18202 (estructura)</translation>
    </message>
    <message>
        <source>DIN 18202 (finished surfaces)</source>
        <translation>DIN 18202 (superficies acabadas)</translation>
    </message>
    <message>
        <source>DIN 18202 (high requirements)</source>
        <translation>DIN 18202 (requisitos elevados)</translation>
    </message>
    <message>
        <source>Tolerance preset for the next review</source>
        <translation>Tolerancias para la próxima revisión</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>Tolerancias</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Elemento</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Storey</source>
        <translation>Planta</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Median |d| (mm)</source>
        <translation>Mediana |d| (mm)</translation>
    </message>
    <message>
        <source>p95 |d| (mm)</source>
        <translation>p95 |d| (mm)</translation>
    </message>
    <message>
        <source>Displacement (mm)</source>
        <translation>Desplazamiento (mm)</translation>
    </message>
    <message>
        <source>Observed (%)</source>
        <translation>Observado (%)</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Fotograma</translation>
    </message>
    <message>
        <source>Scrub through the recording: the headset&apos;s frustum and what it saw</source>
        <translation>Recorrer la grabación: el campo de visión de las gafas y lo que vieron</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 de %2</translation>
    </message>
    <message>
        <source>Apply nudge</source>
        <translation>Aplicar ajuste</translation>
    </message>
    <message>
        <source>Re-register</source>
        <translation>Volver a registrar</translation>
    </message>
    <message>
        <source>Nudge step: metres along x, y, z; tenths of a degree per centimetre for yaw</source>
        <translation>Paso de ajuste: metros en x, y, z; décimas de grado por centímetro para el giro</translation>
    </message>
    <message>
        <source>Review again with the nudged pose; it is recorded in the session&apos;s log</source>
        <translation>Revisar de nuevo con la pose ajustada; queda registrada en el registro de la sesión</translation>
    </message>
    <message>
        <source>Register the session again with the engine, from scratch</source>
        <translation>Registrar de nuevo la sesión con el motor, desde cero</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>as registered</source>
        <translation>como se registró</translation>
    </message>
    <message>
        <source>%1, %2, %3 mm; yaw %4 deg</source>
        <translation>%1, %2, %3 mm; giro %4°</translation>
    </message>
    <message>
        <source>How well the scan lies on the workspace at the nudged pose, measured as the registration measures it</source>
        <translation>Cuánto se ajusta el escaneo al espacio de trabajo en la pose desplazada, medido como lo mide el registro</translation>
    </message>
    <message>
        <source>Align by hand...</source>
        <translation>Alinear a mano...</translation>
    </message>
    <message>
        <source>6 DoF</source>
        <translation>6 GDL</translation>
    </message>
    <message>
        <source>Also tilt the pose (pitch and roll); usually only the turn about the vertical is needed</source>
        <translation>Inclinar también la pose (cabeceo y alabeo); normalmente solo hace falta el giro alrededor de la vertical</translation>
    </message>
    <message>
        <source>When the engine cannot register the session: set the scan level in the room selected in the Pack dock, then nudge it into place with the live fitness as a guide</source>
        <translation>Cuando el motor no puede registrar la sesión: coloque el escaneo nivelado en la sala seleccionada en el panel Paquete y luego ajústelo guiándose por el ajuste en vivo</translation>
    </message>
    <message>
        <source>; pitch %1, roll %2 deg</source>
        <translation>; cabeceo %1, alabeo %2 grados</translation>
    </message>
    <message>
        <source>Live fit</source>
        <translation>Ajuste en vivo</translation>
    </message>
</context>
<context>
    <name>plumb::studio::ReviewWork</name>
    <message>
        <source>Align by hand</source>
        <translation>Alinear a mano</translation>
    </message>
    <message>
        <source>Select the room the session was recorded in, in the Pack dock&apos;s list of workspaces, then try again.</source>
        <translation>Seleccione la sala en la que se grabó la sesión en la lista de espacios de trabajo del panel Paquete y vuelva a intentarlo.</translation>
    </message>
    <message>
        <source>fitness %1, RMSE %2 mm (reviewed pose: %3, %4 mm)</source>
        <translation>ajuste %1, RMSE %2 mm (pose revisada: %3, %4 mm)</translation>
    </message>
    <message>
        <source>Open a session</source>
        <translation>Abrir una sesión</translation>
    </message>
    <message>
        <source>A review needs the model and its pack: open or build the pack first.</source>
        <translation>Una revisión necesita el modelo y su paquete: abra o cree primero el paquete.</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>Tolerancias</translation>
    </message>
    <message>
        <source>Reviewing %1</source>
        <translation>Revisando %1</translation>
    </message>
    <message>
        <source>Session %1 reviewed: %2 elements in view.</source>
        <translation>Sesión %1 revisada: %2 elementos a la vista.</translation>
    </message>
    <message>
        <source>Aligned by hand in %1 (engine: fitness %2, RMSE %3 mm, margin %4); uncertainty %5 mm.</source>
        <translation>Alineado a mano en %1 (motor: ajuste %2, RMSE %3 mm, margen %4); incertidumbre %5 mm.</translation>
    </message>
    <message>
        <source>Placed by QR markers in %1: fitness %2, RMSE %3 mm, margin %4; uncertainty %5 mm.</source>
        <translation>Colocado con marcadores QR en %1: ajuste %2, RMSE %3 mm, margen %4; incertidumbre %5 mm.</translation>
    </message>
    <message>
        <source>Registered in %1 from QR markers refined on the geometry: fitness %2, RMSE %3 mm, margin %4; uncertainty %5 mm.</source>
        <translation>Registrado en %1 a partir de marcadores QR, refinado con la geometría: ajuste %2, RMSE %3 mm, margen %4; incertidumbre %5 mm.</translation>
    </message>
    <message>
        <source>Registered in %1: fitness %2, RMSE %3 mm, margin to the runner-up %4; uncertainty %5 mm.</source>
        <translation>Registrado en %1: ajuste %2, RMSE %3 mm, margen sobre el segundo candidato %4; incertidumbre %5 mm.</translation>
    </message>
    <message>
        <source>Open the session first (File &gt; Open Session).</source>
        <translation>Abra primero la sesión (Archivo &gt; Abrir sesión).</translation>
    </message>
    <message>
        <source>Exporting %1</source>
        <translation>Exportando %1</translation>
    </message>
    <message>
        <source>Exported %1.</source>
        <translation>%1 exportado.</translation>
    </message>
    <message>
        <source>Open topics</source>
        <translation>Abrir temas</translation>
    </message>
    <message>
        <source>Open the site&apos;s model first: topics are shown on its elements.</source>
        <translation>Abra primero el modelo de la obra: los temas se muestran sobre sus elementos.</translation>
    </message>
    <message>
        <source>Topics of %1: %2.</source>
        <translation>Temas de %1: %2.</translation>
    </message>
    <message>
        <source>Update the topics</source>
        <translation>Actualizar los temas</translation>
    </message>
    <message>
        <source>Review a session first: its findings update the topics.</source>
        <translation>Revise primero una sesión: sus hallazgos actualizan los temas.</translation>
    </message>
    <message>
        <source>Updating the topics of %1</source>
        <translation>Actualizando los temas de %1</translation>
    </message>
    <message>
        <source>Topics updated in %1: %2 verified, %3 still out, %4 new, %5 closed.</source>
        <translation>Temas actualizados en %1: %2 verificados, %3 siguen fuera, %4 nuevos, %5 cerrados.</translation>
    </message>
</context>
<context>
    <name>plumb::studio::SceneView</name>
    <message>
        <source>Deviation (mm)</source>
        <translation>Desviación (mm)</translation>
    </message>
</context>
<context>
    <name>plumb::studio::TaskRunner</name>
    <message>
        <source>Busy</source>
        <translation>Ocupado</translation>
    </message>
    <message>
        <source>Wait for %1 to finish, or cancel it (Esc).</source>
        <translation>Espere a que termine %1 o cancélelo (Esc).</translation>
    </message>
    <message>
        <source>%1: cancelled, nothing was written.</source>
        <translation>%1: cancelado, no se escribió nada.</translation>
    </message>
    <message>
        <source>%1 failed.</source>
        <translation>%1 falló.</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1 falló</translation>
    </message>
    <message>
        <source>%1: done.</source>
        <translation>%1: hecho.</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
</context>
<context>
    <name>plumb::studio::TopicsPanel</name>
    <message>
        <source>Open a BCF archive of the site (File &gt; Open Topics).</source>
        <translation>Abra un archivo BCF de la obra (Archivo &gt; Abrir temas).</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Título</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Elemento</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Sala</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Fecha</translation>
    </message>
    <message>
        <source>Comments</source>
        <translation>Comentarios</translation>
    </message>
    <message>
        <source>Topics in %1: %2</source>
        <translation>Temas en %1: %2</translation>
    </message>
    <message>
        <source>Assigned to</source>
        <translation>Asignado a</translation>
    </message>
    <message>
        <source>Topics in %1: %2 (%3 notes on the update; hover for them)</source>
        <translation>Temas en %1: %2 (%3 notas sobre la actualización; pase el ratón para verlas)</translation>
    </message>
</context>
<context>
    <name>plumb::studio::WorkspaceWork</name>
    <message>
        <source>Rename workspace to %1</source>
        <translation>Renombrar el espacio de trabajo a %1</translation>
    </message>
    <message>
        <source>Include workspace</source>
        <translation>Incluir el espacio de trabajo</translation>
    </message>
    <message>
        <source>Leave out workspace</source>
        <translation>Excluir el espacio de trabajo</translation>
    </message>
    <message>
        <source>Invalid parameter</source>
        <translation>Parámetro no válido</translation>
    </message>
    <message>
        <source>Previewing the workspaces</source>
        <translation>Vista previa de los espacios de trabajo</translation>
    </message>
    <message>
        <source>Preview: %1 cells kept, %2 of %3 probes in %4 workspaces, %5 of %6 sight lines visible (%7).</source>
        <translation>Vista previa: %1 celdas conservadas, %2 de %3 sondas en %4 espacios de trabajo, %5 de %6 líneas de visión visibles (%7).</translation>
    </message>
    <message>
        <source>probes and sight lines reused</source>
        <translation>sondas y líneas de visión reutilizadas</translation>
    </message>
    <message>
        <source>probes reused, sight lines tested again</source>
        <translation>sondas reutilizadas, líneas de visión comprobadas de nuevo</translation>
    </message>
    <message>
        <source>all computed</source>
        <translation>todo calculado</translation>
    </message>
    <message>
        <source>Place a marker</source>
        <translation>Colocar un marcador</translation>
    </message>
    <message>
        <source>%1

Click a flat part of a wall or floor that the pack&apos;s rooms see, away from corners and openings.</source>
        <translation>%1

Haga clic en una parte plana de una pared o del suelo que vean las salas del paquete, lejos de esquinas y aberturas.</translation>
    </message>
    <message>
        <source>Place marker %1</source>
        <translation>Colocar el marcador %1</translation>
    </message>
    <message>
        <source>Marker %1 placed on %2.</source>
        <translation>Marcador %1 colocado en %2.</translation>
    </message>
    <message>
        <source>Writing the marker sheet %1</source>
        <translation>Escribiendo la hoja de marcadores %1</translation>
    </message>
    <message>
        <source>Marker sheet written to %1.</source>
        <translation>Hoja de marcadores escrita en %1.</translation>
    </message>
    <message>
        <source>Workspaces</source>
        <translation>Espacios de trabajo</translation>
    </message>
    <message>
        <source>Merge workspaces %1 and %2</source>
        <translation>Unir los espacios de trabajo %1 y %2</translation>
    </message>
    <message>
        <source>Split workspace %1</source>
        <translation>Dividir el espacio de trabajo %1</translation>
    </message>
    <message>
        <source>%1: %2 workspaces; %3 rebuilt, %4 shell rays cast anew for %5 probes (%6 probes reused).</source>
        <translation>%1: %2 espacios de trabajo; %3 reconstruidos, %4 rayos de envolvente lanzados de nuevo para %5 sondas (%6 sondas reutilizadas).</translation>
    </message>
    <message>
        <source>Edits of the project</source>
        <translation>Ediciones del proyecto</translation>
    </message>
    <message>
        <source>The project merges or splits workspaces, which needs the model the pack was prepared from. Open that model, then the project again.</source>
        <translation>El proyecto une o divide espacios de trabajo, lo que necesita el modelo con el que se preparó el paquete. Abra ese modelo y luego el proyecto de nuevo.</translation>
    </message>
    <message>
        <source>Applying the project&apos;s workspace edits</source>
        <translation>Aplicando las ediciones de espacios de trabajo del proyecto</translation>
    </message>
    <message>
        <source>Writing the pack with the edits</source>
        <translation>Escribiendo el paquete con los cambios</translation>
    </message>
    <message>
        <source>%1 workspaces written to %2 (SHA-256 %3).</source>
        <translation>%1 espacios de trabajo escritos en %2 (SHA-256 %3).</translation>
    </message>
    <message>
        <source>%1: %2 points at %3 cm.</source>
        <translation>%1: %2 puntos a %3 cm.</translation>
    </message>
</context>
</TS>
