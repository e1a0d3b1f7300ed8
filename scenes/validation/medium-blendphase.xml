<?xml version="1.0" encoding="utf-8"?>
<!-- A ball of homogeneous fog bounded by a null sphere whose phase function blends a
     forward Henyey-Greenstein lobe and a backward one by a weight that varies in space
     (a grid, volumes/smoke.vol, over the ball's bounding box: 0 at its rim, up to 1 in
     its centre), with a diffuse cube half inside it, on a floor; a rectangle lamp above
     and a constant environment light it. A second fog, in a null cube, blends a
     tabulated phase function and an isotropic one by a constant 0.3. sample_emitters
     (both fogs) is a parameter. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="sample_emitters" value="true"/>

    <integrator type="volpath"/>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.6, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.3, 0.4, 0.6"/>
    </emitter>
    <medium type="homogeneous" id="fog">
        <rgb name="albedo" value="0.9, 0.75, 0.6"/>
        <float name="sigma_t" value="2"/>
        <boolean name="sample_emitters" value="$sample_emitters"/>
        <phase type="blendphase">
            <volume type="gridvolume" name="weight">
                <string name="filename" value="volumes/smoke.vol"/>
                <transform name="to_world"><scale value="1.4"/><translate x="-1" y="0" z="-0.7"/></transform>
            </volume>
            <phase type="hg" name="phase_0"><float name="g" value="0.85"/></phase>
            <phase type="hg" name="phase_1"><float name="g" value="-0.5"/></phase>
        </phase>
    </medium>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="-0.3" y="0.7" z="0"/>
        <float name="radius" value="0.7"/>
        <bsdf type="null"/>
        <ref name="interior" id="fog"/>
    </shape>
    <shape type="cube" id="block">
        <transform name="to_world"><scale value="0.25"/><rotate y="1" angle="30"/><translate value="0.35, 0.25, 0.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="cube" id="haze">
        <transform name="to_world"><scale value="0.35"/><translate value="1.1, 0.6, -0.6"/></transform>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <float name="albedo" value="0.95"/>
            <float name="sigma_t" value="3"/>
            <boolean name="sample_emitters" value="$sample_emitters"/>
            <phase type="blendphase">
                <float name="weight" value="0.3"/>
                <phase type="tabphase" name="phase_0">
                    <string name="values" value="0.5, 0.2, 0.1, 0.3, 2, 6"/>
                </phase>
                <phase type="isotropic" name="phase_1"/>
            </phase>
        </medium>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate value="0.3, 2.4, 0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
</scene>
