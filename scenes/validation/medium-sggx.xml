<?xml version="1.0" encoding="utf-8"?>
<!-- A heterogeneous medium of SGGX microflakes: the density of volumes/smoke.vol, scaled,
     and the flake matrices of volumes/sggx.vol (make_volumes.py: surface-like flakes
     above, fibre-like below, turning across the box), both grids over one box inside a
     null cube, before a diffuse backdrop; a rectangle lamp at the side and a constant
     environment light it. The orthographic camera looks straight down -z, so every ray
     from it meets the medium with wi = +z, the one incident direction (with -z) at which
     Mitsuba 3.9.1 samples SGGX normals as it evaluates them: with max_depth 2 every
     scattering event is one of those. max_depth is a parameter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>

    <integrator type="volpath">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="orthographic">
        <transform name="to_world">
            <scale x="1.3" y="1.3"/>
            <lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.35, 0.45"/>
    </emitter>
    <medium type="heterogeneous" id="flakes">
        <volume type="gridvolume" name="sigma_t">
            <string name="filename" value="volumes/smoke.vol"/>
            <transform name="to_world"><scale value="1.6"/><translate value="-0.8, -0.8, -0.8"/></transform>
        </volume>
        <rgb name="albedo" value="0.95, 0.85, 0.7"/>
        <float name="scale" value="10"/>
        <phase type="sggx">
            <volume type="gridvolume" name="S">
                <string name="filename" value="volumes/sggx.vol"/>
                <transform name="to_world"><scale value="1.6"/><translate value="-0.8, -0.8, -0.8"/></transform>
            </volume>
        </phase>
    </medium>
    <shape type="cube" id="bounds">
        <transform name="to_world"><scale value="0.8"/></transform>
        <bsdf type="null"/>
        <ref name="interior" id="flakes"/>
    </shape>
    <shape type="rectangle" id="backdrop">
        <transform name="to_world"><scale value="2"/><translate value="0, 0, -1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.6"/><rotate y="1" angle="-90"/><translate value="2.2, 0.8, 0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter>
    </shape>
</scene>
