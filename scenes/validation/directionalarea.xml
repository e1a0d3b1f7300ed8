<?xml version="1.0" encoding="utf-8"?>
<!-- Directional area emitters, which light nothing a camera-side integrator can see: a
     sphere carrying one (no BSDF of its own: an emitter shape's default, black) and a
     panel carrying one with a diffuse BSDF, both in front of a rectangle area light and
     lit by it and a point light over a floor. They take two of the four shares of the
     uniform emitter selection; with hide_emitters camera rays pass through both. The
     integrator (path, volpath or volpathmis), max_depth and hide_emitters are parameters. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="integrator" value="path"/>
    <default name="max_depth" value="-1"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="$integrator">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 4" target="0, 0.6, 0" up="0, 1, 0"/>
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
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.6"/><translate value="0, 0.9, -1.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="4, 3.5, 3"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.5" z="0"/>
        <float name="radius" value="0.45"/>
        <emitter type="directionalarea"><rgb name="radiance" value="20, 20, 20"/></emitter>
    </shape>
    <emitter type="directionalarea" id="panel-light">
        <rgb name="radiance" value="5, 1, 1"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.4"/><rotate y="1" angle="-30"/><translate value="0.7, 0.6, 0.2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.8"/></bsdf>
        <ref id="panel-light"/>
    </shape>
    <emitter type="point">
        <point name="position" x="1.0" y="2.2" z="1.5"/>
        <rgb name="intensity" value="3, 3, 3"/>
    </emitter>
</scene>
