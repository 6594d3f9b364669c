#include "GmshGeometry.H"

#include "GeoScriptCheck.H"

#include "DidYouMean.H"

#include "Error.H"

#include <gmsh.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

extern char** environ;

namespace sph
{

namespace
{

bool scriptCommandsAllowed = false;


//- gmsh initialise/finalise around the reading of one file
struct GmshSession
{
    explicit GmshSession(bool verbose)
    {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
    }
    ~GmshSession() { gmsh::finalize(); }
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;
};

//- A temporary directory removed on scope exit
struct TempDir
{
    std::filesystem::path path;
    TempDir()
    {
        std::string tmpl = (std::filesystem::temp_directory_path() / "sphGeometry-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) throw FatalError("cannot create a temporary directory in " + tmpl);
        path = tmpl;
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

std::string lowerExtension(const std::filesystem::path& p)
{
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
}

//- Run a program (no shell), stdout+stderr to logFile; returns exit status
int runProgram(const std::vector<std::string>& args, const std::filesystem::path& logFile)
{
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return -1;
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

//- Merge nodes that coincide within tol (nodes of different files or of
//  foreign meshes are not always shared)
class PointMerger
{
public:
    explicit PointMerger(double tol) : tol_(tol) {}

    std::size_t id(const Vector2& p)
    {
        const auto ci = static_cast<std::int64_t>(std::floor(p[0] / tol_));
        const auto cj = static_cast<std::int64_t>(std::floor(p[1] / tol_));
        for (std::int64_t i = ci - 1; i <= ci + 1; ++i)
            for (std::int64_t j = cj - 1; j <= cj + 1; ++j)
            {
                const auto it = grid_.find({i, j});
                if (it == grid_.end()) continue;
                for (const auto k : it->second)
                    if (norm(points_[k] - p) <= tol_) return k;
            }
        points_.push_back(p);
        grid_[{ci, cj}].push_back(points_.size() - 1);
        return points_.size() - 1;
    }
    const Vector2& point(std::size_t k) const { return points_[k]; }

private:
    double tol_;
    std::vector<Vector2> points_;
    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> grid_;
};

using Edge = std::pair<std::size_t, std::size_t>;   // directed, merged node ids

//- Chain directed edges into polylines, following the edges' direction where
//  possible; open chains start at their end points
std::vector<std::vector<std::size_t>> chainEdges(const std::vector<Edge>& edges, std::vector<bool>& closed)
{
    std::map<std::size_t, std::vector<std::size_t>> adj;   // node -> edge indices
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
        adj[edges[e].first].push_back(e);
        adj[edges[e].second].push_back(e);
    }
    std::vector<bool> used(edges.size(), false);
    std::vector<std::vector<std::size_t>> chains;
    closed.clear();

    auto walk = [&](std::size_t start) {
        std::vector<std::size_t> chain{start};
        std::size_t cur = start, nFwd = 0, nBwd = 0;
        for (;;)
        {
            std::size_t pick = edges.size();
            for (const auto e : adj[cur])
                if (!used[e] && (pick == edges.size() || edges[e].first == cur)) pick = e;
            if (pick == edges.size()) break;
            used[pick] = true;
            const bool fwd = edges[pick].first == cur;
            (fwd ? nFwd : nBwd)++;
            cur = fwd ? edges[pick].second : edges[pick].first;
            chain.push_back(cur);
            if (cur == start) break;
        }
        const bool isClosed = chain.size() > 2 && chain.back() == chain.front();
        if (isClosed) chain.pop_back();
        if (nBwd > nFwd) std::reverse(chain.begin(), chain.end());
        chains.push_back(chain);
        closed.push_back(isClosed);
    };

    // open chains: from end points (odd degree), forward-starting ones first
    std::vector<std::size_t> ends;
    for (const auto& [node, es] : adj)
        if (es.size() % 2 == 1) ends.push_back(node);
    std::stable_sort(ends.begin(), ends.end(), [&](std::size_t a, std::size_t b) {
        auto fwd = [&](std::size_t n) {
            for (const auto e : adj[n]) if (edges[e].first == n) return true;
            return false;
        };
        return fwd(a) && !fwd(b);
    });
    for (const auto n : ends)
        while (std::any_of(adj[n].begin(), adj[n].end(), [&](std::size_t e) { return !used[e]; })) walk(n);
    // closed loops
    for (std::size_t e = 0; e < edges.size(); ++e)
        if (!used[e]) walk(edges[e].first);
    return chains;
}

//- Open the file; CAD input is meshed in 1D only: surfaces are read through
//  their boundary curves
void openGeometry(const std::filesystem::path& path, bool isCad, double meshSize)
{
    gmsh::open(path.string());
    if (isCad)
    {
        if (meshSize > 0.0)
        {
            gmsh::option::setNumber("Mesh.MeshSizeMax", meshSize);
            gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
            gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
        }
        gmsh::model::mesh::generate(1);
    }
}

//- The model's nodes, merged by position
struct MeshNodes
{
    PointMerger merger;
    std::map<std::size_t, std::size_t> idOf;   // gmsh node tag -> merged id
};

MeshNodes readNodes(const std::string& fileName)
{
    std::vector<std::size_t> nodeTags;
    std::vector<double> coord, pcoord;
    gmsh::model::mesh::getNodes(nodeTags, coord, pcoord, -1, -1, false, false);
    if (nodeTags.empty()) throw FatalError(fileName + ": the geometry has no mesh nodes (no curves?)");
    BoundingBox box;
    double zmin = coord[2], zmax = coord[2];
    for (std::size_t i = 0; i < nodeTags.size(); ++i)
    {
        box.add({coord[3 * i], coord[3 * i + 1]});
        zmin = std::min(zmin, coord[3 * i + 2]);
        zmax = std::max(zmax, coord[3 * i + 2]);
    }
    const double scale = std::max(box.diagonal(), 1e-300);
    if (zmax - zmin > 1e-9 * scale)
    {
        std::ostringstream os;
        os << fileName << ": the geometry is not planar (z from " << zmin << " to " << zmax
           << "); twoPhaseSph is 2D and needs geometry in a plane z = const";
        throw FatalError(os.str());
    }
    MeshNodes nodes{PointMerger(1e-9 * scale), {}};
    for (std::size_t i = 0; i < nodeTags.size(); ++i)
        nodes.idOf[nodeTags[i]] = nodes.merger.id({coord[3 * i], coord[3 * i + 1]});
    return nodes;
}

//- Primary-node edges of the elements of one entity; returns the number of
//  elements of dimension dim
std::size_t entityEdges(const MeshNodes& nodes, int dim, int tag, std::vector<Edge>& out)
{
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elemTags, elemNodes;
    gmsh::model::mesh::getElements(types, elemTags, elemNodes, dim, tag);
    std::size_t n = 0;
    for (std::size_t t = 0; t < types.size(); ++t)
    {
        std::string name;
        int edim = 0, order = 0, numNodes = 0, numPrimary = 0;
        std::vector<double> local;
        gmsh::model::mesh::getElementProperties(types[t], name, edim, order, numNodes, local, numPrimary);
        if (edim != dim || numNodes <= 0) continue;
        const std::size_t ne = elemNodes[t].size() / std::size_t(numNodes);
        for (std::size_t e = 0; e < ne; ++e)
        {
            const std::size_t* elem = &elemNodes[t][e * std::size_t(numNodes)];
            const int nEdges = dim == 1 ? 1 : numPrimary;
            for (int k = 0; k < nEdges; ++k)
            {
                const std::size_t a = nodes.idOf.at(elem[k]);
                const std::size_t b = nodes.idOf.at(elem[(k + 1) % numPrimary]);
                if (a != b) out.emplace_back(a, b);
            }
            ++n;
        }
    }
    return n;
}

std::vector<Polyline> toPolylines(const MeshNodes& nodes, const std::vector<std::vector<std::size_t>>& chains,
                                  const std::vector<bool>& closed)
{
    std::vector<Polyline> lines;
    for (std::size_t c = 0; c < chains.size(); ++c)
    {
        Polyline l;
        l.closed = closed[c];
        for (const auto k : chains[c]) l.points.push_back(nodes.merger.point(k));
        lines.push_back(std::move(l));
    }
    return lines;
}

//- Edges of the surfaces that occur an odd number of times: their boundary.
//  A surface's edges come from its bounding curves, or from its 2D elements
//  where those curves carry no elements.
std::vector<Edge> surfaceBoundaryEdges(const std::string& fileName, const MeshNodes& nodes, const std::string& name,
                                       const std::vector<int>& tags)
{
    std::map<Edge, std::pair<int, Edge>> count;   // undirected key -> (count, first directed)
    for (const int tag : tags)
    {
        std::vector<Edge> edges;
        bool curvesOk = true;
        gmsh::vectorpair bnd;
        gmsh::model::getBoundary({{2, tag}}, bnd, false, false, false);
        if (bnd.empty()) curvesOk = false;
        for (const auto& [d, c] : bnd)
            if (d != 1 || entityEdges(nodes, 1, std::abs(c), edges) == 0) curvesOk = false;
        if (!curvesOk)
        {
            edges.clear();
            if (entityEdges(nodes, 2, tag, edges) == 0)
                throw FatalError(fileName + ": physical surface '" + name + "': surface " + std::to_string(tag)
                                 + " has neither 2D elements nor meshed boundary curves");
        }
        for (const auto& e : edges)
        {
            const Edge k{std::min(e.first, e.second), std::max(e.first, e.second)};
            auto it = count.find(k);
            if (it == count.end()) count.emplace(k, std::make_pair(1, e));
            else ++it->second.first;
        }
    }
    std::vector<Edge> boundary;
    for (const auto& [k, ce] : count)
        if (ce.first % 2 == 1) boundary.push_back(ce.second);
    return boundary;
}

//- Closed loops bounding the surfaces (FatalError if a loop is open)
std::vector<Polyline> surfaceLoops(const std::string& fileName, const MeshNodes& nodes, const std::string& name,
                                   const std::vector<int>& tags)
{
    const std::vector<Edge> boundary = surfaceBoundaryEdges(fileName, nodes, name, tags);
    std::vector<bool> closed;
    const auto chains = chainEdges(boundary, closed);
    for (std::size_t c = 0; c < chains.size(); ++c)
        if (!closed[c])
            throw FatalError(fileName + ": physical surface '" + name + "': its boundary is not closed near ("
                             + std::to_string(nodes.merger.point(chains[c].front())[0]) + " "
                             + std::to_string(nodes.merger.point(chains[c].front())[1]) + ")");
    if (chains.empty())
        throw FatalError(fileName + ": physical surface '" + name + "' has no boundary");
    return toPolylines(nodes, chains, closed);
}

std::vector<Polyline> curvePolylines(const MeshNodes& nodes, const std::vector<int>& tags)
{
    std::vector<Edge> edges;
    for (const int tag : tags) entityEdges(nodes, 1, std::abs(tag), edges);
    std::vector<bool> closed;
    const auto chains = chainEdges(edges, closed);
    return toPolylines(nodes, chains, closed);
}

using NamedPolylines = std::map<std::string, std::vector<Polyline>>;

//- The physical surfaces and curves by name; returns false if the model has
//  no physical group at all
bool readPhysicalGroups(const std::string& fileName, const MeshNodes& nodes, NamedPolylines& surfaces,
                        NamedPolylines& curves)
{
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups);
    for (const auto& [dim, tag] : groups)
    {
        if (dim != 1 && dim != 2) continue;
        std::string name;
        gmsh::model::getPhysicalName(dim, tag, name);
        if (name.empty()) name = std::to_string(tag);
        std::vector<int> tags;
        gmsh::model::getEntitiesForPhysicalGroup(dim, tag, tags);
        if (dim == 2) surfaces[name] = surfaceLoops(fileName, nodes, name, tags);
        else
        {
            auto lines = curvePolylines(nodes, tags);
            if (lines.empty())
                throw FatalError(fileName + ": physical curve '" + name + "' has no 1D elements");
            curves[name] = std::move(lines);
        }
    }
    return !groups.empty();
}

//- Without physical groups (typical of meshio conversions): all surfaces as
//  "all" with their boundary as the curve "boundary", all curves as "all"
void readAllEntities(const std::string& fileName, const MeshNodes& nodes, NamedPolylines& surfaces,
                     NamedPolylines& curves)
{
    gmsh::vectorpair ents;
    std::vector<int> tags;
    gmsh::model::getEntities(ents, 2);
    for (const auto& e : ents) tags.push_back(e.second);
    if (!tags.empty())
    {
        surfaces["all"] = surfaceLoops(fileName, nodes, "all", tags);
        curves["boundary"] = surfaces["all"];
    }
    ents.clear();
    tags.clear();
    gmsh::model::getEntities(ents, 1);
    for (const auto& e : ents) tags.push_back(e.second);
    auto lines = curvePolylines(nodes, tags);
    if (!lines.empty()) curves["all"] = std::move(lines);
}

} // namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

GmshGeometry::GmshGeometry(const std::filesystem::path& file, double meshSize, bool verbose)
:
    file_(file)
{
    if (!std::filesystem::exists(file))
        throw FatalError(file.string() + ": geometry file not found");
    if (std::filesystem::is_directory(file))
        throw FatalError(file.string() + ": geometry file is a directory");

    static const std::set<std::string> cad{".geo", ".geo_unrolled", ".brep", ".step", ".stp", ".iges", ".igs"};
    const std::string ext = lowerExtension(file);
    if ((ext == ".geo" || ext == ".geo_unrolled") && !scriptCommandsAllowed) checkGeoScript(file, 0);
    if (cad.count(ext))
        load(file, true, meshSize, verbose);
    else if (ext == ".msh")
        load(file, false, meshSize, verbose);
    else
    {
        // foreign format: convert with meshio
        TempDir tmp;
        const auto msh = tmp.path / "converted.msh";
        const auto log = tmp.path / "meshio.log";
        const char* py = std::getenv("SPH_PYTHON");
        const std::string python = py && *py ? py : "/usr/bin/python3";
        const int rc = runProgram({python, "-c",
            "import sys, meshio\n"
            "meshio.write(sys.argv[2], meshio.read(sys.argv[1]), file_format='gmsh22', binary=False)\n",
            std::filesystem::absolute(file).string(), msh.string()}, log);
        if (rc != 0 || !std::filesystem::exists(msh))
        {
            std::ifstream in(log);
            std::string line, lastLine;
            while (std::getline(in, line))
                if (!line.empty()) lastLine = line;
            throw FatalError(file.string() + ": cannot convert this geometry file with meshio (" + python
                             + " -c 'import meshio; meshio.read(...)'"
                             + (rc < 0 ? std::string(" could not be run") : ": " + lastLine)
                             + "); use a gmsh .geo or .msh file or a format meshio reads");
        }
        load(msh, false, meshSize, verbose);
    }
}


// * * * * * * * * * * * * * * * * * Loading * * * * * * * * * * * * * * * * //

void GmshGeometry::load(const std::filesystem::path& path, bool isCad, double meshSize, bool verbose)
{
    const std::string fileName = file_.string();
    GmshSession session(verbose);
    try
    {
        openGeometry(path, isCad, meshSize);
        const MeshNodes nodes = readNodes(fileName);
        if (!readPhysicalGroups(fileName, nodes, surfaces_, curves_))
            readAllEntities(fileName, nodes, surfaces_, curves_);
    }
    catch (const FatalError&)
    {
        throw;
    }
    catch (const std::string& s)
    {
        throw FatalError(fileName + ": gmsh: " + s);
    }
    catch (const std::exception& e)
    {
        throw FatalError(fileName + ": gmsh: " + e.what());
    }
    catch (...)
    {
        std::string err;
        try { gmsh::logger::getLastError(err); } catch (...) {}
        throw FatalError(fileName + ": gmsh could not read the geometry" + (err.empty() ? "" : ": " + err));
    }
}


// * * * * * * * * * * * * * * * * * Access  * * * * * * * * * * * * * * * * //

std::vector<std::string> GmshGeometry::surfaceNames() const
{
    std::vector<std::string> n;
    for (const auto& kv : surfaces_) n.push_back(kv.first);
    return n;
}

std::vector<std::string> GmshGeometry::curveNames() const
{
    std::vector<std::string> n;
    for (const auto& kv : curves_) n.push_back(kv.first);
    return n;
}

std::string GmshGeometry::available() const
{
    auto list = [](const std::vector<std::string>& v) {
        if (v.empty()) return std::string(" (none)");
        std::string s;
        for (const auto& n : v) s += " " + n;
        return s;
    };
    return "physical surfaces:" + list(surfaceNames()) + "; physical curves:" + list(curveNames());
}

const std::vector<Polyline>& GmshGeometry::surface(const std::string& name) const
{
    const auto it = surfaces_.find(name);
    if (it == surfaces_.end())
        throw FatalError(file_.string() + ": no physical surface named '" + name + "'"
                         + (hasCurve(name) ? " ('" + name + "' is a physical curve)" : didYouMean(name, surfaceNames()))
                         + "; available " + available());
    return it->second;
}

const std::vector<Polyline>& GmshGeometry::curve(const std::string& name) const
{
    const auto it = curves_.find(name);
    if (it == curves_.end())
        throw FatalError(file_.string() + ": no physical curve named '" + name + "'"
                         + (hasSurface(name) ? " ('" + name + "' is a physical surface)" : didYouMean(name, curveNames()))
                         + "; available " + available());
    return it->second;
}

void GmshGeometry::allowScriptCommands(bool on)
{
    scriptCommandsAllowed = on;
}

} // namespace sph
